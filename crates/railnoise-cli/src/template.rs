//! `railnoise template`: commented scenario files to start from.

use crate::say;

/// The scenario templates, one per kind of command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Template {
    /// A case for `run`, `sweep` and `hybrid-check` (the reference case).
    Run,
    /// The [contact] table from the contact geometry instead of a constant.
    Contact,
    /// A physical track for `track` (Table 1).
    Track,
    /// A finite-element wheel for `wheel-modes` (the UIC 920 mm preset).
    WheelModes,
    /// The air and the radiators for `radiation`.
    Radiation,
    /// A flat and the rolling noise beside it for `noise` and `noise-sweep`.
    Noise,
}

impl Template {
    /// The template's text: TOML that runs as it is, every optional key commented out at its
    /// default.
    pub fn text(self) -> &'static str {
        match self {
            Template::Run => include_str!("../templates/run.toml"),
            Template::Contact => include_str!("../templates/contact.toml"),
            Template::Track => include_str!("../templates/track.toml"),
            Template::WheelModes => include_str!("../templates/wheel-modes.toml"),
            Template::Radiation => include_str!("../templates/radiation.toml"),
            Template::Noise => include_str!("../templates/noise.toml"),
        }
    }
}

/// Prints a template.
pub fn template(which: Template) {
    say(which.text().trim_end());
}
