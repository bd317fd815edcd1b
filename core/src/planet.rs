//! Planets: size, gravity field, rotation, and the gas constants that heating and Mach need.

use serde::Serialize;

use super::heating::RadiativeGas;

/// A spherical planet with a J2 gravity term and a rigidly co-rotating atmosphere.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Planet {
    /// Identifier used in scenario files (`earth`, `mars`, …).
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Reference (equatorial) radius R (m); altitude is measured above the sphere of this radius.
    pub radius_m: f64,
    /// Gravitational parameter μ = GM (m³/s²).
    pub mu_m3_s2: f64,
    /// Sidereal rotation rate ω about the north pole (rad/s); negative for retrograde spin.
    pub rotation_rad_s: f64,
    /// Second zonal harmonic J2 (dimensionless), referred to `radius_m`.
    pub j2: f64,
    /// Sutton–Graves constant k for the atmosphere's gas (kg^½/m); `None` without an atmosphere.
    pub sutton_graves_k: Option<f64>,
    /// The gas of the Tauber–Sutton radiative relation, where one exists (Earth air, Mars CO₂).
    pub radiative_gas: Option<RadiativeGas>,
    /// Specific gas constant of the atmosphere R = R*/M (J/(kg·K)); used for the isothermal
    /// temperature of the exponential model.
    pub gas_constant_j_kg_k: f64,
    /// Ratio of specific heats γ of the atmosphere's gas (for the speed of sound).
    pub heat_capacity_ratio: f64,
    /// Default exponential-model surface density ρ0 (kg/m³); 0 without an atmosphere.
    pub exp_surface_density_kg_m3: f64,
    /// Default exponential-model scale height H (m).
    pub exp_scale_height_m: f64,
    /// RGB tint for the renderer (0–1), a plain colour for planets drawn without a map.
    pub tint_rgb: [f32; 3],
}

impl Planet {
    /// Surface gravity μ/R² (m/s²) of the spherical planet (no J2, no rotation).
    pub fn surface_gravity_m_s2(&self) -> f64 {
        self.mu_m3_s2 / (self.radius_m * self.radius_m)
    }

    /// Whether the planet has an atmosphere at all.
    pub fn has_atmosphere(&self) -> bool {
        self.exp_surface_density_kg_m3 > 0.0
    }
}

/// Earth. R = 6378.137 km, ω = 7.292115e-5 rad/s (WGS 84, NIMA TR8350.2); μ = 3.986004418e14
/// m³/s² (IERS Conventions 2010); J2 = 1.08263e-3 (Vallado, *Fundamentals of Astrodynamics*,
/// 4th ed., Table D-3). Sutton–Graves k = 1.7415e-4 kg^½/m for air (Sutton & Graves, NASA TR
/// R-376, 1971). Air R = 287.053 J/(kg K), γ = 1.4. Exponential defaults ρ0 = 1.225 kg/m³
/// (US76 sea level) and H = 7.2 km (a common entry-analysis fit).
pub const EARTH: Planet = Planet {
    id: "earth",
    name: "Earth",
    radius_m: 6_378_137.0,
    mu_m3_s2: 3.986_004_418e14,
    rotation_rad_s: 7.292_115e-5,
    j2: 1.082_63e-3,
    sutton_graves_k: Some(1.7415e-4),
    radiative_gas: Some(RadiativeGas::EarthAir),
    gas_constant_j_kg_k: 287.053,
    heat_capacity_ratio: 1.4,
    exp_surface_density_kg_m3: 1.225,
    exp_scale_height_m: 7_200.0,
    tint_rgb: [0.18, 0.36, 0.72],
};

/// Mars. R = 3396.2 km (equatorial, IAU WGCCRE 2009, Archinal et al. 2011); μ = 4.282837e13
/// m³/s² (JPL DE440 GM); ω = 7.088218e-5 rad/s (sidereal day 88 642.66 s); J2 = 1.96045e-3
/// (Konopliv et al. 2011, MRO110B). Sutton–Graves k = 1.9027e-4 kg^½/m for CO₂ (Sutton & Graves
/// 1971). CO₂ R = 188.92 J/(kg K), γ = 1.29. Exponential defaults ρ0 = 0.020 kg/m³, H = 11.1 km
/// (NASA Mars fact sheet).
pub const MARS: Planet = Planet {
    id: "mars",
    name: "Mars",
    radius_m: 3_396_200.0,
    mu_m3_s2: 4.282_837e13,
    rotation_rad_s: 7.088_218e-5,
    j2: 1.960_45e-3,
    sutton_graves_k: Some(1.9027e-4),
    radiative_gas: Some(RadiativeGas::MarsCo2),
    gas_constant_j_kg_k: 188.92,
    heat_capacity_ratio: 1.29,
    exp_surface_density_kg_m3: 0.020,
    exp_scale_height_m: 11_100.0,
    tint_rgb: [0.76, 0.38, 0.20],
};

/// Venus. R = 6051.8 km (IAU WGCCRE 2009); μ = 3.248586e14 m³/s² (JPL DE440); ω = −2.9924e-7
/// rad/s (retrograde, sidereal period 243.0226 d); J2 = 4.458e-6 (Konopliv et al. 1999).
/// CO₂ atmosphere: Sutton–Graves k = 1.9027e-4 kg^½/m (the CO₂ value, as for Mars), R = 188.92
/// J/(kg K), γ = 1.29. Exponential defaults ρ0 = 65 kg/m³, H = 15.9 km (NASA Venus fact sheet).
pub const VENUS: Planet = Planet {
    id: "venus",
    name: "Venus",
    radius_m: 6_051_800.0,
    mu_m3_s2: 3.248_586e14,
    rotation_rad_s: -2.9924e-7,
    j2: 4.458e-6,
    sutton_graves_k: Some(1.9027e-4),
    radiative_gas: None,
    gas_constant_j_kg_k: 188.92,
    heat_capacity_ratio: 1.29,
    exp_surface_density_kg_m3: 65.0,
    exp_scale_height_m: 15_900.0,
    tint_rgb: [0.86, 0.74, 0.48],
};

/// Titan. R = 2574.73 km (Zebker et al. 2009); μ = 8.97814e12 m³/s² (JPL SAT441); ω = 4.5607e-6
/// rad/s (synchronous, 15.945 d); J2 = 3.1808e-5 (Iess et al. 2010). N₂ atmosphere: R = 296.8
/// J/(kg K), γ = 1.4; Sutton–Graves k is taken as air's 1.7415e-4 kg^½/m (Titan's atmosphere is
/// ~95% N₂; a dedicated N₂ value is not among our references). Exponential defaults ρ0 = 5.44
/// kg/m³ (Huygens HASI, Fulchignoni et al. 2005) and H = 20.6 km (R T / g at 94 K).
pub const TITAN: Planet = Planet {
    id: "titan",
    name: "Titan",
    radius_m: 2_574_730.0,
    mu_m3_s2: 8.978_14e12,
    rotation_rad_s: 4.5607e-6,
    j2: 3.1808e-5,
    sutton_graves_k: Some(1.7415e-4),
    radiative_gas: None,
    gas_constant_j_kg_k: 296.8,
    heat_capacity_ratio: 1.4,
    exp_surface_density_kg_m3: 5.44,
    exp_scale_height_m: 20_600.0,
    tint_rgb: [0.85, 0.62, 0.28],
};

/// The Moon (no atmosphere). R = 1737.4 km (IAU WGCCRE 2009); μ = 4.9048695e12 m³/s² (JPL
/// DE440); ω = 2.6617e-6 rad/s (synchronous, 27.3217 d); J2 = 2.0330e-4 (GRAIL, Konopliv et al.
/// 2013).
pub const MOON: Planet = Planet {
    id: "moon",
    name: "Moon",
    radius_m: 1_737_400.0,
    mu_m3_s2: 4.904_869_5e12,
    rotation_rad_s: 2.6617e-6,
    j2: 2.0330e-4,
    sutton_graves_k: None,
    radiative_gas: None,
    gas_constant_j_kg_k: 0.0,
    heat_capacity_ratio: 1.0,
    exp_surface_density_kg_m3: 0.0,
    exp_scale_height_m: 1.0,
    tint_rgb: [0.62, 0.62, 0.60],
};

/// Jupiter. R = 71 492 km (equatorial, 1 bar, IAU WGCCRE 2009); μ = 1.26686534e17 m³/s², ω =
/// 1.758518e-4 rad/s (System III, 9.925 h), J2 = 1.4736e-2 (the values AMAT uses, after JPL).
/// H₂/He atmosphere: R = 3614 J/(kg K) (mean molar mass 2.30 g/mol), γ = 1.44; Sutton–Graves k
/// = 6.556e-5 kg^½/m for H₂/He (AMAT's value). Exponential default: ρ0 = 0.16 kg/m³ at 1 bar,
/// H = 24 km, a least-squares fit of ln ρ over 0–450 km of the Galileo probe's measured profile
/// (Seiff et al., J. Geophys. Res. 103, 1998).
pub const JUPITER: Planet = Planet {
    id: "jupiter",
    name: "Jupiter",
    radius_m: 71_492_000.0,
    mu_m3_s2: 1.266_865_34e17,
    rotation_rad_s: 1.758_518e-4,
    j2: 1.4736e-2,
    sutton_graves_k: Some(6.556e-5),
    radiative_gas: None,
    gas_constant_j_kg_k: 3614.0,
    heat_capacity_ratio: 1.44,
    exp_surface_density_kg_m3: 0.16,
    exp_scale_height_m: 24_000.0,
    tint_rgb: [0.80, 0.70, 0.56],
};

/// Every built-in planet.
pub const PLANETS: [&Planet; 6] = [&EARTH, &MARS, &VENUS, &TITAN, &MOON, &JUPITER];

/// Finds a built-in planet by its scenario identifier (case-insensitive).
pub fn by_id(id: &str) -> Option<&'static Planet> {
    PLANETS
        .iter()
        .copied()
        .find(|p| p.id.eq_ignore_ascii_case(id.trim()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surface_gravity_matches_known_values() {
        // Earth's μ/R² at the equator is 9.798 m/s² (no rotation): within 0.01 m/s².
        assert!((EARTH.surface_gravity_m_s2() - 9.798).abs() < 0.01);
        // Mars 3.71 m/s² (NASA fact sheet, equatorial): within 0.02.
        assert!((MARS.surface_gravity_m_s2() - 3.71).abs() < 0.02);
        // Moon 1.62 m/s².
        assert!((MOON.surface_gravity_m_s2() - 1.62).abs() < 0.01);
        // Jupiter 24.79 m/s² at the 1-bar equator without rotation (NASA fact sheet).
        assert!((JUPITER.surface_gravity_m_s2() - 24.79).abs() < 0.05);
        // Titan 1.352 m/s².
        assert!((TITAN.surface_gravity_m_s2() - 1.354).abs() < 0.01);
    }

    #[test]
    fn lookup_is_case_insensitive() {
        assert_eq!(by_id("Mars").unwrap().id, "mars");
        assert!(by_id("pluto").is_none());
    }
}
