//! Messages of the file as a whole and of any key: its size, its TOML, unknown keys and values,
//! a value out of its range, a table's rows.

/// (id, English template).
pub(super) const MESSAGES: &[(&str, &str)] = &[
    ("out_of_range", "{value} is out of range: allowed {range}"),
    (
        "file_too_large",
        "{bytes} bytes is too large for a scenario file: allowed [0, {max}] bytes (1 MiB)",
    ),
    (
        "too_many_rows",
        "{rows} rows is too many: allowed [1, {max}] rows",
    ),
    (
        "unknown_value",
        "unknown value {value} (allowed: {allowed})",
    ),
    ("needs_a_point", "needs at least one [x, y] point"),
    ("unknown_key", "unknown key (allowed: {allowed})"),
    ("invalid_value", "{detail}"),
    ("not_toml", "not valid TOML: {detail}"),
    (
        "not_toml_at",
        "not valid TOML: {detail} (line {line}, column {column})",
    ),
];
