//! Units of a model: any consistent set of length, mass and time. Only the names are needed for
//! labels and the standard gravity that turns g²/Hz into the model's own acceleration units.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Length {
    #[serde(rename = "mm")]
    Millimetre,
    #[serde(rename = "m")]
    Metre,
    #[serde(rename = "in")]
    Inch,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Mass {
    #[serde(rename = "Mg")]
    Tonne,
    #[serde(rename = "kg")]
    Kilogram,
    #[serde(rename = "g")]
    Gram,
    #[serde(rename = "lbf-s2/in")]
    PoundForceSecondSquaredPerInch,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Units {
    pub length: Length,
    pub mass: Mass,
    pub time: String,
    /// Standard gravity in length/time²: 1 g in the model's acceleration unit.
    pub gravity: f64,
}

/// Standard gravity, 9.80665 m/s² exactly (CGPM 1901).
const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

impl Length {
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "mm" => Some(Length::Millimetre),
            "m" => Some(Length::Metre),
            "in" => Some(Length::Inch),
            _ => None,
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            Length::Millimetre => "mm",
            Length::Metre => "m",
            Length::Inch => "in",
        }
    }

    /// One of this length unit in metres.
    pub fn metres(self) -> f64 {
        match self {
            Length::Millimetre => 1e-3,
            Length::Metre => 1.0,
            Length::Inch => 0.0254,
        }
    }

    /// Standard gravity in this length unit per s².
    pub fn standard_gravity(self) -> f64 {
        match self {
            Length::Millimetre => STANDARD_GRAVITY_M_S2 * 1000.0,
            Length::Metre => STANDARD_GRAVITY_M_S2,
            Length::Inch => STANDARD_GRAVITY_M_S2 / 0.0254,
        }
    }
}

impl Mass {
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "Mg" => Some(Mass::Tonne),
            "kg" => Some(Mass::Kilogram),
            "g" => Some(Mass::Gram),
            "lbf-s2/in" => Some(Mass::PoundForceSecondSquaredPerInch),
            _ => None,
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            Mass::Tonne => "Mg",
            Mass::Kilogram => "kg",
            Mass::Gram => "g",
            Mass::PoundForceSecondSquaredPerInch => "lbf-s2/in",
        }
    }
}

impl Units {
    pub fn length_symbol(&self) -> &'static str {
        self.length.symbol()
    }

    pub fn velocity_symbol(&self) -> String {
        format!("{}/{}", self.length.symbol(), self.time)
    }

    pub fn acceleration_symbol(&self) -> String {
        format!("{}/{}^2", self.length.symbol(), self.time)
    }

    /// The force unit the set implies (N for mm–Mg–s and m–kg–s, lbf for in–lbf·s²/in–s).
    pub fn force_symbol(&self) -> String {
        match (self.length, self.mass, self.time.as_str()) {
            (Length::Millimetre, Mass::Tonne, "s") | (Length::Metre, Mass::Kilogram, "s") => {
                "N".into()
            }
            (Length::Inch, Mass::PoundForceSecondSquaredPerInch, "s") => "lbf".into(),
            (l, m, t) => format!("{}*{}/{}^2", m.symbol(), l.symbol(), t),
        }
    }

    pub fn stiffness_symbol(&self) -> String {
        format!("{}/{}", self.force_symbol(), self.length.symbol())
    }

    pub fn inertia_symbol(&self) -> String {
        format!("{}*{}^2", self.mass.symbol(), self.length.symbol())
    }

    pub fn angle_symbol(&self) -> &'static str {
        "rad"
    }
}
