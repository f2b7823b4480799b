//! Structured scenarios for the fuzz harness: a shipped scenario with a few mutations, each a
//! plain value so that proptest can shrink a failing case to the mutation that matters.
//!
//! Numbers are drawn relative to the key's plausible range in `railnoise::scenario::RANGES`
//! (inside it, at its edges, just beyond them) or from the values that break arithmetic (0,
//! negatives, 1e-300, 1e300, the largest float, `nan`, `inf`). Every generated scenario gets
//! `[simulation] max_steps = 300000` unless a mutation sets that key itself, so that no case
//! does more than a fraction of a second of integration.

use std::fmt;

use proptest::prelude::*;
use railnoise::scenario::RANGES;
use toml::{Table, Value};

/// The step bound every generated scenario carries (unless a mutation replaces it).
pub const MAX_STEPS: i64 = 300_000;

/// The profile the measured-profile scenario names, and its contents.
pub const PROFILE_NAME: &str = "profiles/example-flat.csv";
/// The shipped example profile.
pub const PROFILE: &str = include_str!("../../../../../scenarios/profiles/example-flat.csv");

/// The scenarios mutations start from.
pub const BASES: &[&str] = &[
    include_str!("../../../../../scenarios/reference.toml"),
    include_str!("../../../../../scenarios/two-flats.toml"),
    include_str!("../../../../../scenarios/new-flat-1mm.toml"),
    include_str!("../../../../../scenarios/rail-dip-newton-clark.toml"),
    include_str!("../../../../../scenarios/measured-profile.toml"),
    include_str!("../../../../../scenarios/table-1-track.toml"),
    include_str!("../../../../../scenarios/flats-fig13.toml"),
    EVERY_KEY,
];

/// The template of `railnoise template run` with every optional key set.
const EVERY_KEY: &str = r#"
speed_kmh = 80.0
[vehicle]
static_load_kn = 100.0
[wheel]
radius_m = 0.46
model = "two-mass"
[contact]
hertz_constant_gn_per_m1_5 = 93.7
[track]
model = "wu-thompson-2002"
[simulation]
time_step_us = 5.0
revolutions = 1
allow_out_of_range = false
max_steps = 300000
[spectra]
max_band_hz = 10000.0
[[defect]]
kind = "rounded-flat"
depth_mm = 2.0
length_mm = 121.0
name = "rounded flat 2 mm"
"#;

/// Keys a scenario may have that its base may lack, by table ("" for the top level).
const OPTIONAL_KEYS: &[(&str, &str)] = &[
    ("", "speed_kmh"),
    ("simulation", "time_step_us"),
    ("simulation", "revolutions"),
    ("simulation", "periodic_tolerance"),
    ("simulation", "max_revolutions"),
    ("simulation", "allow_out_of_range"),
    ("spectra", "max_band_hz"),
    ("contact", "rail_head_transverse_radius_m"),
    ("contact", "wheel_transverse_radius_m"),
    ("contact", "youngs_modulus_gpa"),
    ("contact", "poisson_ratio"),
    ("track", "fit_order"),
    ("track", "fit_tolerance_db"),
    ("track", "rail_loss_factor"),
    ("track", "pad_stiffness_mn_per_m2"),
    ("modal_wheel", "frequency_limit_hz"),
    ("modal_wheel", "max_order"),
    ("modal_wheel", "element_size_mm"),
    ("modal_wheel", "axle_mass_kg"),
    ("defect", "position_mm"),
    ("defect", "name"),
];

/// A number, relative to the plausible range of the key it is written to.
#[derive(Debug, Clone, Copy)]
pub enum Num {
    /// At this fraction of the plausible range (log-spaced for a positive range).
    Plausible(f64),
    Low,
    High,
    JustBelow,
    JustAbove,
    Zero,
    NegativeZero,
    MinusOne,
    /// Minus a plausible value.
    Negative(f64),
    Tiny,
    Subnormal,
    Huge,
    NegativeHuge,
    Largest,
    Nan,
    Infinity,
    NegativeInfinity,
    /// An integer, as TOML writes one.
    Integer(i64),
}

/// A value of the wrong type.
#[derive(Debug, Clone)]
pub enum Wrong {
    Text(String),
    Boolean,
    EmptyArray,
    Array,
    EmptyTable,
    Table,
}

/// A wheel to put in `[wheel]`.
#[derive(Debug, Clone)]
pub enum WheelGen {
    TwoMass(Num),
    ThreeMass(Num),
    Chain {
        radius: Num,
        masses: Vec<Num>,
        stiffnesses: Vec<Num>,
        dampings: Vec<Num>,
    },
    Unknown,
}

/// A track to put in `[track]`.
#[derive(Debug, Clone)]
pub enum TrackGen {
    WuThompson,
    /// The Fig. 6 coefficients, each scaled by 10^exponent, the order cut to `order`.
    Rational {
        order: usize,
        numerator: Vec<i8>,
        denominator: Vec<i8>,
        extra: Option<Num>,
    },
    /// Table 1 with some keys overridden and maybe a fit order.
    Table1 {
        overrides: Vec<(u16, Num)>,
        fit_order: Option<i64>,
        winkler: bool,
    },
    Continuous {
        overrides: Vec<(u16, Num)>,
    },
    Unknown,
}

/// Settings of `[simulation]`.
#[derive(Debug, Clone)]
pub struct SimGen {
    time_step: Option<Num>,
    revolutions: Option<Revolutions>,
    periodic_tolerance: Option<Num>,
    max_revolutions: Option<i64>,
    allow_out_of_range: Option<bool>,
    max_steps: Option<i64>,
}

/// A `revolutions` value.
#[derive(Debug, Clone)]
pub enum Revolutions {
    Count(i64),
    UntilPeriodic,
    Bogus,
}

/// One `[[defect]]` (or `[[defect.also]]`) table.
#[derive(Debug, Clone)]
pub struct DefectGen {
    kind: u8,
    depth: Option<Num>,
    length: Option<Num>,
    form: Option<bool>,
    name: Option<u8>,
    position: Option<Num>,
    also: Vec<DefectGen>,
}

/// A small `[modal_wheel]` (cheap to solve) for `wheel` and `wheel-modes`.
#[derive(Debug, Clone)]
pub struct ModalGen {
    frequency_limit: f64,
    max_order: i64,
    element_size: f64,
    hub: u8,
    overrides: Vec<(u16, Num)>,
}

/// One change to a scenario.
#[derive(Debug, Clone)]
pub enum Mutation {
    /// Sets an existing leaf (chosen by index) to a number.
    Set(u16, Num),
    /// Sets an optional key (chosen by index) to a number.
    SetOptional(u16, Num),
    /// Sets an existing leaf or table to a value of the wrong type.
    WrongType(u16, Wrong),
    /// Removes an existing leaf or table.
    Remove(u16),
    /// Adds an unknown key to a table.
    ExtraKey(u16),
    /// Adds an unknown table.
    ExtraTable,
    Defects(Vec<DefectGen>),
    Wheel(WheelGen),
    Track(TrackGen),
    Simulation(SimGen),
    Spectra(Num),
    ModalWheel(ModalGen),
}

/// A generated scenario: a base, its mutations and maybe a corruption of the text.
#[derive(Clone)]
pub struct Generated {
    pub base: usize,
    pub mutations: Vec<Mutation>,
    /// Cut the text at this fraction of its length, then append this byte.
    pub corrupt: Option<(f64, u8)>,
}

impl fmt::Debug for Generated {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "base {}, mutations {:?}", self.base, self.mutations)?;
        writeln!(f, "--- scenario ---\n{}--- end ---", self.text())
    }
}

fn num() -> impl Strategy<Value = Num> {
    prop_oneof![
        12 => (0.0..=1.0f64).prop_map(Num::Plausible),
        1 => Just(Num::Low),
        1 => Just(Num::High),
        1 => Just(Num::JustBelow),
        1 => Just(Num::JustAbove),
        1 => Just(Num::Zero),
        1 => Just(Num::NegativeZero),
        1 => Just(Num::MinusOne),
        1 => (0.0..=1.0f64).prop_map(Num::Negative),
        1 => Just(Num::Tiny),
        1 => Just(Num::Subnormal),
        1 => Just(Num::Huge),
        1 => Just(Num::NegativeHuge),
        1 => Just(Num::Largest),
        1 => Just(Num::Nan),
        1 => Just(Num::Infinity),
        1 => Just(Num::NegativeInfinity),
        1 => prop_oneof![
            Just(0i64), Just(1), Just(-1), Just(2), Just(17), Just(1 << 53), Just(i64::MAX),
            Just(i64::MIN), -1000i64..100_000
        ]
        .prop_map(Num::Integer),
    ]
}

/// Mostly plausible numbers: for the parts of a scenario that should usually run.
fn mostly_plausible() -> impl Strategy<Value = Num> {
    prop_oneof![6 => (0.0..=1.0f64).prop_map(Num::Plausible), 1 => num()]
}

fn wrong() -> impl Strategy<Value = Wrong> {
    prop_oneof![
        prop_oneof![
            Just(String::new()),
            Just("80".to_string()),
            Just("nan".to_string()),
            Just("two-mass".to_string()),
            "[a-z ]{0,12}",
        ]
        .prop_map(Wrong::Text),
        Just(Wrong::Boolean),
        Just(Wrong::EmptyArray),
        Just(Wrong::Array),
        Just(Wrong::EmptyTable),
        Just(Wrong::Table),
    ]
}

fn defect(depth: u32) -> BoxedStrategy<DefectGen> {
    let also = if depth == 0 {
        prop_oneof![
            6 => Just(Vec::new()),
            3 => prop::collection::vec(defect(1), 1..3),
            1 => prop::collection::vec(defect(1), 3..6),
        ]
        .boxed()
    } else {
        Just(Vec::new()).boxed()
    };
    (
        prop_oneof![10 => 0u8..3, 1 => 3u8..5],
        prop::option::weighted(0.95, mostly_plausible()),
        prop::option::weighted(0.9, mostly_plausible()),
        prop::option::of(any::<bool>()),
        prop::option::weighted(0.2, any::<u8>()),
        prop::option::weighted(if depth == 0 { 0.1 } else { 0.9 }, mostly_plausible()),
        also,
    )
        .prop_map(
            |(kind, depth, length, form, name, position, also)| DefectGen {
                kind,
                depth,
                length,
                form,
                name,
                position,
                also,
            },
        )
        .boxed()
}

fn wheel() -> impl Strategy<Value = WheelGen> {
    prop_oneof![
        2 => mostly_plausible().prop_map(WheelGen::TwoMass),
        2 => mostly_plausible().prop_map(WheelGen::ThreeMass),
        4 => (1usize..5, 0usize..3, 0usize..3).prop_flat_map(|(n, ds, dd)| {
            // The springs and dampers between n masses are n − 1; sometimes one more or less.
            let springs = (n - 1 + ds).saturating_sub(1);
            let dampers = (n - 1 + dd).saturating_sub(1);
            (
                mostly_plausible(),
                prop::collection::vec(mostly_plausible(), n),
                prop::collection::vec(mostly_plausible(), springs),
                prop::collection::vec(mostly_plausible(), dampers),
            )
                .prop_map(|(radius, masses, stiffnesses, dampings)| WheelGen::Chain {
                    radius,
                    masses,
                    stiffnesses,
                    dampings,
                })
        }),
        1 => Just(WheelGen::Unknown),
    ]
}

fn overrides() -> impl Strategy<Value = Vec<(u16, Num)>> {
    prop::collection::vec((any::<u16>(), mostly_plausible()), 0..3)
}

fn track() -> impl Strategy<Value = TrackGen> {
    prop_oneof![
        2 => Just(TrackGen::WuThompson),
        4 => (
            0usize..6,
            prop::collection::vec(prop_oneof![8 => Just(0i8), 1 => -3i8..4, 1 => Just(100)], 6),
            prop::collection::vec(prop_oneof![8 => Just(0i8), 1 => -3i8..4], 6),
            prop::option::weighted(0.1, num()),
        )
            .prop_map(|(order, numerator, denominator, extra)| TrackGen::Rational {
                order,
                numerator,
                denominator,
                extra
            }),
        2 => (
            overrides(),
            prop::option::weighted(0.3, prop_oneof![1i64..9, Just(0), Just(17), Just(-1)]),
            any::<bool>(),
        )
            .prop_map(|(overrides, fit_order, winkler)| TrackGen::Table1 {
                overrides,
                fit_order,
                winkler
            }),
        1 => overrides().prop_map(|overrides| TrackGen::Continuous { overrides }),
        1 => Just(TrackGen::Unknown),
    ]
}

fn simulation() -> impl Strategy<Value = SimGen> {
    (
        prop::option::weighted(0.3, num()),
        prop::option::weighted(
            0.5,
            prop_oneof![
                3 => prop_oneof![Just(0i64), Just(1), Just(2), Just(3), Just(-1), Just(i64::MAX)]
                    .prop_map(Revolutions::Count),
                3 => Just(Revolutions::UntilPeriodic),
                1 => Just(Revolutions::Bogus),
            ],
        ),
        prop::option::weighted(0.3, num()),
        prop::option::weighted(
            0.3,
            prop_oneof![Just(0i64), Just(1), Just(3), Just(50), Just(-2)],
        ),
        prop::option::weighted(0.3, any::<bool>()),
        prop::option::weighted(
            0.2,
            prop_oneof![Just(0i64), Just(1), Just(1000), Just(MAX_STEPS), Just(-1)],
        ),
    )
        .prop_map(
            |(
                time_step,
                revolutions,
                periodic_tolerance,
                max_revolutions,
                allow_out_of_range,
                max_steps,
            )| SimGen {
                time_step,
                revolutions,
                periodic_tolerance,
                max_revolutions,
                allow_out_of_range,
                max_steps,
            },
        )
}

pub fn modal() -> impl Strategy<Value = ModalGen> {
    (
        300.0..2000.0f64,
        0i64..3,
        20.0..35.0f64,
        0u8..4,
        overrides(),
    )
        .prop_map(
            |(frequency_limit, max_order, element_size, hub, overrides)| ModalGen {
                frequency_limit,
                max_order,
                element_size,
                hub,
                overrides,
            },
        )
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        8 => (any::<u16>(), num()).prop_map(|(k, n)| Mutation::Set(k, n)),
        3 => (any::<u16>(), num()).prop_map(|(k, n)| Mutation::SetOptional(k, n)),
        2 => (any::<u16>(), wrong()).prop_map(|(k, w)| Mutation::WrongType(k, w)),
        2 => any::<u16>().prop_map(Mutation::Remove),
        1 => any::<u16>().prop_map(Mutation::ExtraKey),
        1 => Just(Mutation::ExtraTable),
        4 => prop_oneof![
            6 => prop::collection::vec(defect(0), 1..3),
            1 => prop::collection::vec(defect(0), 3..7),
            1 => Just(Vec::new()),
        ]
        .prop_map(Mutation::Defects),
        4 => wheel().prop_map(Mutation::Wheel),
        4 => track().prop_map(Mutation::Track),
        3 => simulation().prop_map(Mutation::Simulation),
        1 => num().prop_map(Mutation::Spectra),
        1 => modal().prop_map(Mutation::ModalWheel),
    ]
}

/// Generated scenarios: mostly few mutations, a few text corruptions.
pub fn generated() -> impl Strategy<Value = Generated> {
    (
        0..BASES.len(),
        prop_oneof![
            2 => prop::collection::vec(mutation(), 0..2),
            4 => prop::collection::vec(mutation(), 1..4),
            1 => prop::collection::vec(mutation(), 4..9),
        ],
        prop::option::weighted(0.03, (0.0..1.0f64, any::<u8>())),
    )
        .prop_map(|(base, mutations, corrupt)| Generated {
            base,
            mutations,
            corrupt,
        })
}

/// The plausible range of a key (any table that has it), or a generic one.
fn range(key: &str) -> (f64, f64) {
    RANGES
        .iter()
        .find(|r| r.key == key)
        .map_or((0.1, 10.0), |r| (r.low, r.high))
}

mod document;
mod writing;

pub use writing::names_a_key;
