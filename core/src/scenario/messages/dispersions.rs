//! Messages of the Monte Carlo's dispersions.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    (
        "dispersions.two_distributions",
        "give one distribution: { normal = σ } or { uniform = half-width }",
    ),
    (
        "dispersions.missing_distribution",
        "missing: { normal = σ } or { uniform = half-width }",
    ),
    (
        "dispersions.spread_out_of_range",
        "{value} is out of range: allowed [0, {max}] (a spread is not negative)",
    ),
];
