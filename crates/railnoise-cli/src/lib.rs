//! The `railnoise` command-line tool, as a library: [`main_with`] runs one command line and
//! returns its exit code, so tests and harnesses can call every command in-process. The
//! binary (`src/main.rs`) only forwards its arguments.
//!
//! A thin layer over the `railnoise` library: it reads scenario files, runs the model, prints
//! tables and writes CSV, JSON, SVG and PNG.
//!
//! # Exit codes
//!
//! - **0**: success (also `--help` and `--version`).
//! - **1**: something the user can fix. A bad command line or scenario, a value the library
//!   refuses (every [`railnoise::Error`] except the internal ones below), and any problem with
//!   the output directory `--out`: not a directory, under a regular file, not writable, a
//!   directory squatting on the name of an output file, or a write that fails part-way (a full
//!   disk or a quota is the user's environment to fix; the message names the path, and no output
//!   of the command is left behind).
//! - **2**: a failure the user cannot fix: [`railnoise::Error::Numerical`] (a solver that did
//!   not converge), [`railnoise::Error::Diverged`] (the integration produced a non-finite value
//!   after validation accepted the model), and any error not known to be the user's.

mod cnossos;
mod cnossos_flat;
mod grid;
mod hybrid_check;
mod load;
pub mod memory;
mod noise;
mod output;
mod progress;
mod radiation;
mod report;
mod run;
mod spectra;
mod sweep;
pub mod tables;
mod template;
mod track;
mod wheel;
mod wheel_modes;
mod wheel_radiation;
mod wheel_receptance;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// Impact forces and noise from railway wheel flats (Wu & Thompson 2002).
#[derive(Debug, Parser)]
#[command(name = "railnoise", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a scenario: contact force, displacements and the impact summary.
    ///
    /// With no scenario, runs the built-in reference case: a 2 mm / 121 mm rounded flat,
    /// W = 100 kN, 80 km/h, the paper's two-mass wheel and track.
    Run {
        /// Scenario file (TOML); omit it for the built-in reference case.
        scenario: Option<PathBuf>,
        /// Directory for summary.json, time_history.csv, time_history.svg, time_history.png,
        /// force_spectrum.csv, force_spectrum.svg, force_spectrum.png,
        /// equivalent_roughness.csv, equivalent_roughness.svg and equivalent_roughness.png.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Steps of time_history.csv: every step, at most 50 000 rows per case (every k-th
        /// step and the peak), or no file.
        #[arg(long, value_enum, default_value_t = History::Decimated)]
        history: History,
    },
    /// Run a scenario over a grid of speeds and loads, in parallel.
    Sweep {
        /// Scenario file (TOML); every [[defect]] in it is swept.
        scenario: PathBuf,
        /// Speeds [km/h]: start:stop:step (inclusive), a comma list, or one value.
        #[arg(long, allow_hyphen_values = true)]
        speeds_kmh: String,
        /// Static wheel loads [kN], as for the speeds; default: the scenario's load.
        #[arg(long, allow_hyphen_values = true)]
        loads_kn: Option<String>,
        /// Directory for sweep.csv, sweep_bands.csv, sweep.svg and sweep.png.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The hybrid method against direct integration with the three-mass wheel (section 5.3).
    ///
    /// With no scenario, the Fig. 16 case: a new 2 mm flat, 50 kN, 80 km/h.
    HybridCheck {
        /// Scenario file (TOML): its wheel, contact, track and cases; omit it for Fig. 16.
        scenario: Option<PathBuf>,
        /// Run the Fig. 17 grid instead: new flats of 1 and 2 mm × 25/50/100 kN × 40/80/160 km/h.
        #[arg(long)]
        grid: bool,
        /// Directory for hybrid.csv, hybrid.svg and hybrid.png (hybrid_grid.csv, hybrid_grid.svg
        /// and hybrid_grid.png with --grid).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The track: exact receptance, its rational fit (eq. 7) and decay rates, like Fig. 6.
    ///
    /// With no scenario, the Table 1 track fitted at order 4 over 50–5000 Hz.
    Track {
        /// Scenario file (TOML) whose [track] to show; omit it for the Table 1 track.
        scenario: Option<PathBuf>,
        /// Directory for track_receptance.csv, track_fit.json, track_receptance.svg and
        /// track_receptance.png.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The contact-point receptances of the wheel models, like Fig. 8.
    ///
    /// The two-mass and three-mass wheels of the paper, the scenario's own chain if it has one,
    /// and its finite-element wheel (with no scenario, the UIC 920 mm preset).
    Wheel {
        /// Scenario file (TOML); omit it for the paper's wheels and the preset.
        scenario: Option<PathBuf>,
        /// Directory for wheel_receptance.csv, wheel_receptance.svg and wheel_receptance.png.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The wheel's modes from its finite-element model, with its contact-point receptances.
    ///
    /// With no scenario, the UIC 920 mm freight-wheel preset: every mode below 6 kHz for
    /// n = 0 … 10, bore fixed.
    ///
    /// Writes modes.csv, modes.json, modal_wheel_receptance.csv, modal_wheel_receptance.svg,
    /// modal_wheel_receptance.png, wheel_mode_frequencies.svg, wheel_mode_frequencies.png,
    /// wheel_mesh.svg and wheel_mesh.png (no mesh for modes read from a modes_file).
    WheelModes {
        /// Scenario file (TOML) whose [modal_wheel] to solve; omit it for the preset.
        scenario: Option<PathBuf>,
        /// Directory for the files listed above.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Radiation efficiencies per one-third-octave band 50 Hz–10 kHz, by boundary elements:
    /// the rail (vertical and lateral, free field and above the ground), the sleeper, and
    /// every mode of the finite-element wheel (its table cached in radiation.json).
    ///
    /// With no scenario, the UIC 60 rail, a 2.5 m × 0.25 m sleeper and the UIC 920 mm wheel
    /// preset in air.
    Radiation {
        /// Scenario file (TOML) whose [radiation] and [modal_wheel] to use; omit it for the
        /// defaults.
        scenario: Option<PathBuf>,
        /// Directory for rail_radiation.csv, sleeper_radiation.csv, wheel_radiation.csv,
        /// radiation.json and the plots rail_radiation, sleeper_radiation and
        /// wheel_radiation (.svg and .png).
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Leave the wheel out (its modes and their radiation take about 10 s).
        #[arg(long)]
        skip_wheel: bool,
    },
    /// Sound power of one wheel and its track per band, from each source of a scenario: its
    /// rolling roughness ([roughness], [contact_filter]) and each [[defect]] through its
    /// equivalent roughness (eq. 10), like Fig. 20.
    ///
    /// With no scenario, the Fig. 20 case: a new 2 mm flat and the tread-braked roughness
    /// beside it, 100 kN, 80 km/h, the UIC 920 mm wheel preset on the Table 1 track.
    Noise {
        /// Scenario file (TOML); omit it for the Fig. 20 case.
        scenario: Option<PathBuf>,
        /// Speeds [km/h] (start:stop:step, a comma list, or one value); default the
        /// scenario's speed_kmh.
        #[arg(long, allow_hyphen_values = true)]
        speeds_kmh: Option<String>,
        /// What excites the model for a defect; default [noise] input, else the equivalent
        /// roughness.
        #[arg(long, value_enum)]
        input: Option<NoiseInput>,
        /// Directory for noise.csv, noise_components.csv, noise_sensitivity.csv,
        /// noise_summary.json and the plots noise_spectra and noise_components (.svg, .png).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// A-weighted sound power of every source over speeds and loads, in parallel, with its
    /// slope against speed, like Figs. 21 and 23.
    ///
    /// With no scenario, Fig. 21: the four flats of Fig. 13 and the tread-braked roughness,
    /// 100 kN, 30–200 km/h in steps of 10.
    NoiseSweep {
        /// Scenario file (TOML); omit it for Fig. 21.
        scenario: Option<PathBuf>,
        /// Speeds [km/h]; default [noise] speeds_kmh, else 30:200:10.
        #[arg(long, allow_hyphen_values = true)]
        speeds_kmh: Option<String>,
        /// Static wheel loads [kN]; default [noise] loads_kn, else the scenario's load.
        #[arg(long, allow_hyphen_values = true)]
        loads_kn: Option<String>,
        /// `x0`: also the flats' noise from their relative displacement input x0 beside the
        /// equivalent roughness (Fig. 22; rows labelled "<flat>, x0 input").
        #[arg(long, value_enum)]
        input: Option<NoiseInput>,
        /// Directory for noise_sweep.csv, noise_slopes.csv and the plot noise_sweep (with
        /// --input x0 also noise_sweep_x0) as .svg and .png.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// CNOSSOS-EU railway emission of test cases in the format of the Commission's workbook
    /// (2015 coefficients; docs/cnossos.md), one case a CSV row.
    Cnossos {
        /// Case table (CSV): the workbook's input columns, its result columns optional.
        #[arg(long)]
        cases: PathBuf,
        /// Directory for cnossos_cases.csv.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Each flat of a scenario as a CNOSSOS-EU source: its equivalent roughness (eq. 10) on
    /// the directive's wavelength grid 1000 … 0.8 mm in the form of Table G-4, and the rolling
    /// noise L_W,0 of the [cnossos] vehicle with and without it.
    ///
    /// With no scenario, the Fig. 20 flat (new, 2 mm) at 80 km/h and 100 kN on a four-axle
    /// cast-iron-braked vehicle (920 mm wheels, EN ISO 3095 rail, monoblock sleepers on a
    /// medium pad).
    CnossosFlat {
        /// Scenario file (TOML): its [[defect]] tables, run, and its [cnossos] table.
        scenario: Option<PathBuf>,
        /// Speeds [km/h]; default the scenario's speed_kmh.
        #[arg(long, allow_hyphen_values = true)]
        speeds_kmh: Option<String>,
        /// Static wheel loads [kN]; default the scenario's load.
        #[arg(long, allow_hyphen_values = true)]
        loads_kn: Option<String>,
        /// Directory for cnossos_flat_roughness.csv and cnossos_flat.csv.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Print a commented scenario to start from: `railnoise template run > my.toml`.
    ///
    /// It runs as printed; every optional key is there, commented out at its default.
    Template {
        /// Which: run (also for sweep and hybrid-check), contact, track, wheel-modes, radiation
        /// or noise (also for noise-sweep).
        #[arg(value_enum, default_value_t = template::Template::Run)]
        which: template::Template,
    },
}

/// What excites the noise model for a defect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum NoiseInput {
    /// The equivalent roughness of eq. (10) from the time-domain run (the paper's method).
    EquivalentRoughness,
    /// The defect's relative displacement input x0 (ignores the loss of contact).
    X0,
}

impl NoiseInput {
    fn library(self) -> railnoise::scenario::DefectInput {
        use railnoise::scenario::DefectInput;
        match self {
            NoiseInput::EquivalentRoughness => DefectInput::EquivalentRoughness,
            NoiseInput::X0 => DefectInput::X0,
        }
    }
}

/// Which steps `railnoise run` writes to time_history.csv.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum History {
    /// Every integration step.
    Full,
    /// At most 50 000 rows per case: every k-th step, and the step of the peak force.
    Decimated,
    /// No time_history.csv.
    None,
}

impl History {
    fn rows(self) -> railnoise::study::HistoryRows {
        use railnoise::study::HistoryRows;
        match self {
            History::Full => HistoryRows::Full,
            History::Decimated => HistoryRows::default(),
            History::None => HistoryRows::None,
        }
    }
}

/// An error in what the user gave us or in their environment (exit code 1), as opposed to a
/// failure of ours (2): see the exit codes in the crate documentation.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Prints a line to standard output; a closed pipe (`railnoise run | head`) is not an error.
pub fn say(text: impl std::fmt::Display) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout().lock(), "{text}");
}

/// The exit code of a failed command: the first typed error along the chain, outermost first,
/// decides; an error of no known kind is ours (2).
pub fn exit_code(error: &anyhow::Error) -> u8 {
    for cause in error.chain() {
        if cause.is::<InputError>() {
            return 1;
        }
        if let Some(error) = cause.downcast_ref::<railnoise::Error>() {
            return if is_internal(error) { 2 } else { 1 };
        }
    }
    2
}

/// Whether a library error is a failure of ours rather than something the user can change.
fn is_internal(error: &railnoise::Error) -> bool {
    use railnoise::Error as E;
    match error.root() {
        E::Numerical(_) | E::Diverged { .. } | E::BoundaryElementSolve { .. } => true,
        E::OutOfRange { .. }
        | E::Implausible { .. }
        | E::MissingKey { .. }
        | E::MissingTable { .. }
        | E::KeyNotForKind { .. }
        | E::Overlap { .. }
        | E::Inconsistent { .. }
        | E::Profile { .. }
        | E::CaseField { .. }
        | E::TimeStepTooLarge { .. }
        // Settings of the scenario: more revolutions, a looser tolerance, a longer record, a
        // different fit order or band, a finer step.
        | E::NotPeriodic { .. }
        | E::Scenario(_)
        | E::FitOrderUnsupported { .. }
        | E::FitInaccurate { .. }
        | E::DegenerateSection { .. }
        | E::SelfIntersectingSection { .. }
        | E::NonPositiveJacobian { .. }
        | E::FrequencyLimitBelowFirstMode { .. }
        | E::ModalData { .. }
        | E::RadiationTable { .. }
        | E::RecordTooShort { .. }
        | E::BandNotResolved { .. }
        | E::TimeStepTooCoarseForBands { .. }
        | E::NameTooLong { .. }
        | E::TooManyEntries { .. }
        | E::DuplicateLabel { .. }
        | E::TooMuchWork { .. }
        | E::RadiatingBoundary { .. } => false,
        // `root()` never returns `In`; a variant added to the library later is not known to be
        // the user's until it is listed here.
        _ => true,
    }
}

/// Runs one command line (`args[0]` is the program name) and returns its exit code, after
/// printing what the command prints and, on failure, one `error:` line to standard error.
pub fn main_with<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(error) => {
            let code = if error.use_stderr() { 1 } else { 0 };
            let _ = error.print();
            return code;
        }
    };
    match execute(cli.command) {
        Ok(()) => 0,
        Err(error) => {
            eprintln!("error: {error:#}");
            exit_code(&error)
        }
    }
}

fn execute(command: Command) -> anyhow::Result<()> {
    match command {
        Command::Run {
            scenario,
            out,
            history,
        } => run::run(scenario.as_deref(), &out, history.rows()),
        Command::Sweep {
            scenario,
            speeds_kmh,
            loads_kn,
            out,
        } => sweep::sweep(&scenario, &speeds_kmh, loads_kn.as_deref(), &out),
        Command::HybridCheck {
            scenario,
            grid,
            out,
        } => hybrid_check::hybrid(scenario.as_deref(), grid, &out),
        Command::Track { scenario, out } => track::track(scenario.as_deref(), &out),
        Command::Wheel { scenario, out } => wheel::wheel(scenario.as_deref(), &out),
        Command::WheelModes { scenario, out } => {
            wheel_modes::wheel_modes(scenario.as_deref(), &out)
        }
        Command::Radiation {
            scenario,
            out,
            skip_wheel,
        } => radiation::radiation(scenario.as_deref(), &out, skip_wheel),
        Command::Noise {
            scenario,
            speeds_kmh,
            input,
            out,
        } => noise::noise_command(
            scenario.as_deref(),
            speeds_kmh.as_deref(),
            input.map(NoiseInput::library),
            &out,
        ),
        Command::NoiseSweep {
            scenario,
            speeds_kmh,
            loads_kn,
            input,
            out,
        } => noise::noise_sweep_command(
            scenario.as_deref(),
            speeds_kmh.as_deref(),
            loads_kn.as_deref(),
            input.map(NoiseInput::library),
            &out,
        ),
        Command::Cnossos { cases, out } => cnossos::cnossos(&cases, &out),
        Command::CnossosFlat {
            scenario,
            speeds_kmh,
            loads_kn,
            out,
        } => cnossos_flat::cnossos_flat(
            scenario.as_deref(),
            speeds_kmh.as_deref(),
            loads_kn.as_deref(),
            &out,
        ),
        Command::Template { which } => {
            template::template(which);
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use railnoise::Error;

    fn code(error: impl Into<anyhow::Error>) -> u8 {
        exit_code(&error.into())
    }

    #[test]
    fn internal_library_failures_exit_with_2() {
        let numerical = Error::Numerical("the eigensolver did not converge".into());
        let diverged = Error::Diverged {
            time_ms: 1.0,
            what: "the contact force".into(),
        };
        for error in [numerical, diverged] {
            assert_eq!(code(error.clone()), 2, "{error}");
            assert_eq!(code(error.clone().within("[[defect]] 2")), 2, "{error}");
            let located = anyhow::Error::new(error.clone()).context("in bad.toml");
            assert_eq!(exit_code(&located), 2, "{error}");
        }
    }

    #[test]
    fn library_errors_in_the_input_exit_with_1() {
        let errors = [
            Error::MissingKey {
                key: "radius_m".into(),
                table: "[wheel]".into(),
            },
            Error::Scenario("unknown key".into()),
            Error::NotPeriodic {
                revolutions: 3,
                change: 0.1,
                tolerance: 1e-6,
            },
            Error::Inconsistent {
                message: "no".into(),
            }
            .within("[track]"),
        ];
        for error in errors {
            let located = anyhow::Error::new(error.clone()).context("in bad.toml");
            assert_eq!(exit_code(&located), 1, "{error}");
        }
    }

    #[test]
    fn input_errors_exit_with_1_and_untyped_errors_with_2() {
        assert_eq!(code(InputError("--out is a file".into())), 1);
        let wrapped = anyhow::Error::new(InputError("x".into())).context("writing out");
        assert_eq!(exit_code(&wrapped), 1);
        assert_eq!(code(std::io::Error::other("a bug of ours")), 2);
    }
}
