//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod radiation;
pub mod track;
pub mod wheel_fe;

use std::path::PathBuf;

use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::interaction::{simulate, CoupledSystem, ImpactSummary, SimulationOptions};
use railnoise::scenario::{Case, Scenario};

/// Wheel radius of the paper, section 4.3 [m].
pub const RADIUS: f64 = 0.46;

/// The repository's `scenarios/` folder.
pub fn scenarios_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

/// The first case of a shipped scenario file.
pub fn shipped_case(name: &str) -> Case {
    let dir = scenarios_dir();
    let text = std::fs::read_to_string(dir.join(name)).expect("scenario file");
    let read = |file: &str| std::fs::read_to_string(dir.join(file)).map_err(|e| e.to_string());
    Scenario::from_toml(&text)
        .unwrap()
        .cases(&read)
        .unwrap()
        .remove(0)
}

/// The summary of a shipped scenario at a speed [km/h] and load [kN].
pub fn summary_at(name: &str, speed_kmh: f64, load_kn: f64) -> ImpactSummary {
    let case = shipped_case(name).with_load(load_kn * 1e3).unwrap();
    simulate(
        &case.system,
        &case.trajectory,
        speed_kmh / 3.6,
        &SimulationOptions::summary_only(),
    )
    .unwrap()
    .summary
}

/// A flat of eq. (4) on the paper's wheel.
pub fn rounded_flat(depth: f64, length: f64) -> WheelTrajectory {
    WheelTrajectory::single(
        Defect::RoundedFlat(ParabolicFlat::rounded_flat(depth, length, RADIUS).unwrap()),
        RADIUS,
    )
    .unwrap()
}

/// The paper's system (Fig. 7 wheel, Fig. 6 track, C_H = 93.7 GN/m^1.5) under a load [N].
pub fn paper_system(load: f64) -> CoupledSystem {
    let case = shipped_case("reference.toml");
    case.with_load(load).unwrap().system
}

/// The UIC 920 mm preset wheel (its finite elements, 2 s), solved once per test binary.
pub fn preset_wheel() -> &'static railnoise::wheel::ModalWheel {
    static WHEEL: std::sync::OnceLock<railnoise::wheel::ModalWheel> = std::sync::OnceLock::new();
    WHEEL.get_or_init(|| {
        railnoise::scenario::ModalWheelSpec::default()
            .modal_wheel(RADIUS, &|_| Err("no files".into()), &mut |_| {})
            .expect("the preset wheel")
    })
}
