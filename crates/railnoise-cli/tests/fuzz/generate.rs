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
pub const PROFILE: &str = include_str!("../../../../scenarios/profiles/example-flat.csv");

/// The scenarios mutations start from.
pub const BASES: &[&str] = &[
    include_str!("../../../../scenarios/reference.toml"),
    include_str!("../../../../scenarios/two-flats.toml"),
    include_str!("../../../../scenarios/new-flat-1mm.toml"),
    include_str!("../../../../scenarios/rail-dip-newton-clark.toml"),
    include_str!("../../../../scenarios/measured-profile.toml"),
    include_str!("../../../../scenarios/table-1-track.toml"),
    include_str!("../../../../scenarios/flats-fig13.toml"),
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

impl Num {
    /// The TOML value of this number for `key`.
    pub fn value(self, key: &str) -> Value {
        let (low, high) = range(key);
        let plausible = |t: f64| {
            if low > 0.0 {
                low * (high / low).powf(t)
            } else {
                low + (high - low) * t
            }
        };
        Value::Float(match self {
            Num::Plausible(t) => plausible(t),
            Num::Low => low,
            Num::High => high,
            Num::JustBelow => low - 1e-9 * (high - low).abs().max(1.0),
            Num::JustAbove => high * (1.0 + 1e-9),
            Num::Zero => 0.0,
            Num::NegativeZero => -0.0,
            Num::MinusOne => -1.0,
            Num::Negative(t) => -plausible(t),
            Num::Tiny => 1e-300,
            Num::Subnormal => 5e-324,
            Num::Huge => 1e300,
            Num::NegativeHuge => -1e300,
            Num::Largest => f64::MAX,
            Num::Nan => f64::NAN,
            Num::Infinity => f64::INFINITY,
            Num::NegativeInfinity => f64::NEG_INFINITY,
            Num::Integer(i) => return Value::Integer(i),
        })
    }
}

impl Wrong {
    fn value(&self) -> Value {
        match self {
            Wrong::Text(text) => Value::String(text.clone()),
            Wrong::Boolean => Value::Boolean(true),
            Wrong::EmptyArray => Value::Array(Vec::new()),
            Wrong::Array => Value::Array(vec![Value::Float(1.0), Value::Float(2.0)]),
            Wrong::EmptyTable => Value::Table(Table::new()),
            Wrong::Table => {
                let mut table = Table::new();
                table.insert("value".into(), Value::Float(1.0));
                Value::Table(table)
            }
        }
    }
}

/// One step of a path into a TOML document.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every path to a value (leaves, arrays and tables) below `value`, parents first.
fn paths(value: &Value, prefix: &mut Vec<Step>, found: &mut Vec<Vec<Step>>) {
    match value {
        Value::Table(table) => {
            for (key, child) in table {
                prefix.push(Step::Key(key.clone()));
                found.push(prefix.clone());
                paths(child, prefix, found);
                prefix.pop();
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                prefix.push(Step::Index(i));
                found.push(prefix.clone());
                paths(child, prefix, found);
                prefix.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(root: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    let mut value = root;
    for step in path {
        value = match (step, value) {
            (Step::Key(key), Value::Table(table)) => table.get_mut(key)?,
            (Step::Index(i), Value::Array(items)) => items.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(value)
}

/// The last key along a path: the key whose range a number is drawn from.
fn key_of(path: &[Step]) -> &str {
    path.iter()
        .rev()
        .find_map(|s| match s {
            Step::Key(k) => Some(k.as_str()),
            Step::Index(_) => None,
        })
        .unwrap_or("")
}

fn remove(root: &mut Value, path: &[Step]) {
    let Some((last, parent)) = path.split_last() else {
        return;
    };
    match (last, at(root, parent)) {
        (Step::Key(key), Some(Value::Table(table))) => {
            table.remove(key);
        }
        (Step::Index(i), Some(Value::Array(items))) if *i < items.len() => {
            items.remove(*i);
        }
        _ => {}
    }
}

fn table<'a>(root: &'a mut Value, name: &str) -> &'a mut Table {
    let Value::Table(top) = root else {
        unreachable!("a document is a table")
    };
    if name.is_empty() {
        return top;
    }
    let entry = top
        .entry(name.to_string())
        .or_insert_with(|| Value::Table(Table::new()));
    if !entry.is_table() {
        *entry = Value::Table(Table::new());
    }
    entry.as_table_mut().expect("a table")
}

fn float(value: f64) -> Value {
    Value::Float(value)
}

/// The Fig. 6 coefficients of eq. (7), SI.
const NUMERATOR: [f64; 4] = [3.28e-06, 0.0187, 23.6, 39700.0];
const DENOMINATOR: [f64; 4] = [1770.0, 12_600_000.0, 7_870_000_000.0, 3_930_000_000_000.0];

/// The physical keys of `table-1` and `continuous`, at their Table 1 values.
const TABLE_1: &[(&str, f64)] = &[
    ("rail_youngs_modulus_gpa", 210.0),
    ("rail_shear_modulus_gpa", 77.0),
    ("rail_density_kg_per_m3", 7850.0),
    ("rail_loss_factor", 0.02),
    ("rail_area_cm2", 76.9),
    ("rail_second_moment_cm4", 3055.0),
    ("rail_shear_coefficient", 0.4),
    ("pad_stiffness_mn_per_m2", 583.0),
    ("pad_loss_factor", 0.25),
    ("sleeper_mass_kg_per_m", 270.0),
    ("ballast_stiffness_mn_per_m2", 83.3),
    ("ballast_loss_factor", 1.0),
    ("sleeper_spacing_m", 0.6),
];

const MODAL_KEYS: &[&str] = &[
    "tread_radius_mm",
    "rim_width_mm",
    "rim_depth_mm",
    "web_thickness_mm",
    "web_offset_mm",
    "hub_bore_radius_mm",
    "hub_outer_radius_mm",
    "hub_width_mm",
    "loss_factor",
    "youngs_modulus_gpa",
    "poisson_ratio",
    "density_kg_per_m3",
    "axle_mass_kg",
];

impl DefectGen {
    fn table(&self, index: usize) -> Value {
        let mut t = Table::new();
        let kind = [
            "new-flat",
            "rounded-flat",
            "rail-dip",
            "profile",
            "square-flat",
        ][self.kind as usize % 5];
        t.insert("kind".into(), Value::String(kind.into()));
        if kind == "profile" {
            t.insert("file".into(), Value::String(PROFILE_NAME.into()));
            if let Some(form) = self.form {
                let surface = if form { "rail" } else { "wheel" };
                t.insert("surface".into(), Value::String(surface.into()));
            }
        } else {
            if let Some(depth) = self.depth {
                t.insert("depth_mm".into(), depth.value("depth_mm"));
            }
            if let Some(length) = self.length {
                t.insert("length_mm".into(), length.value("length_mm"));
            }
            if let (Some(form), "new-flat") = (self.form, kind) {
                let form = if form { "exact" } else { "approximate" };
                t.insert("form".into(), Value::String(form.into()));
            }
        }
        if let Some(name) = self.name {
            let name = match name % 4 {
                0 => String::new(),
                1 => "same".to_string(),
                2 => "x".repeat(201),
                _ => format!("defect {index} ✓ \"quoted\", comma"),
            };
            t.insert("name".into(), Value::String(name));
        }
        if let Some(position) = self.position {
            t.insert("position_mm".into(), position.value("position_mm"));
        }
        if !self.also.is_empty() {
            let also = self.also.iter().map(|d| d.table(index)).collect();
            t.insert("also".into(), Value::Array(also));
        }
        Value::Table(t)
    }
}

impl WheelGen {
    fn table(&self) -> Table {
        let mut t = Table::new();
        let mut put = |key: &str, value: Value| {
            t.insert(key.to_string(), value);
        };
        match self {
            WheelGen::TwoMass(radius) | WheelGen::ThreeMass(radius) => {
                let model = if matches!(self, WheelGen::TwoMass(_)) {
                    "two-mass"
                } else {
                    "three-mass"
                };
                put("model", Value::String(model.into()));
                put("radius_m", radius.value("radius_m"));
            }
            WheelGen::Chain {
                radius,
                masses,
                stiffnesses,
                dampings,
            } => {
                put("model", Value::String("chain".into()));
                put("radius_m", radius.value("radius_m"));
                let list = |nums: &[Num], key: &str| {
                    Value::Array(nums.iter().map(|n| n.value(key)).collect())
                };
                put("masses_kg", list(masses, "masses_kg"));
                put(
                    "stiffnesses_gn_per_m",
                    list(stiffnesses, "stiffnesses_gn_per_m"),
                );
                put("dampings_kns_per_m", list(dampings, "dampings_kns_per_m"));
            }
            WheelGen::Unknown => {
                put("model", Value::String("four-mass".into()));
                put("radius_m", float(0.46));
            }
        }
        t
    }
}

impl TrackGen {
    fn table(&self) -> Table {
        let mut t = Table::new();
        let physical = |t: &mut Table, overrides: &[(u16, Num)]| {
            for (key, value) in TABLE_1 {
                t.insert(key.to_string(), float(*value));
            }
            for (index, num) in overrides {
                let key = TABLE_1[*index as usize % TABLE_1.len()].0;
                t.insert(key.to_string(), num.value(key));
            }
        };
        match self {
            TrackGen::WuThompson => {
                t.insert("model".into(), Value::String("wu-thompson-2002".into()));
            }
            TrackGen::Rational {
                order,
                numerator,
                denominator,
                extra,
            } => {
                t.insert("model".into(), Value::String("rational".into()));
                let scaled = |base: &[f64; 4], exponents: &[i8]| -> Vec<Value> {
                    (0..*order)
                        .map(|i| {
                            let value = base[i % 4] * 10f64.powi(exponents[i] as i32);
                            float(if exponents[i] == 100 { 1e300 } else { value })
                        })
                        .collect()
                };
                let mut numerator = scaled(&NUMERATOR, numerator);
                if let Some(extra) = extra {
                    numerator.push(extra.value("numerator_si"));
                }
                t.insert("numerator_si".into(), Value::Array(numerator));
                t.insert(
                    "denominator_si".into(),
                    Value::Array(scaled(&DENOMINATOR, denominator)),
                );
            }
            TrackGen::Table1 {
                overrides,
                fit_order,
                winkler,
            } => {
                t.insert("model".into(), Value::String("table-1".into()));
                for (index, num) in overrides {
                    let key = TABLE_1[*index as usize % TABLE_1.len()].0;
                    t.insert(key.to_string(), num.value(key));
                }
                if let Some(order) = fit_order {
                    t.insert("fit_order".into(), Value::Integer(*order));
                }
                if *winkler {
                    t.insert("foundation".into(), Value::String("winkler".into()));
                }
            }
            TrackGen::Continuous { overrides } => {
                t.insert("model".into(), Value::String("continuous".into()));
                physical(&mut t, overrides);
                t.insert("beam".into(), Value::String("timoshenko".into()));
                t.insert(
                    "foundation".into(),
                    Value::String("pad-sleeper-ballast".into()),
                );
            }
            TrackGen::Unknown => {
                t.insert("model".into(), Value::String("ballastless".into()));
            }
        }
        t
    }
}

impl Generated {
    /// The scenario as a TOML document.
    pub fn document(&self) -> Value {
        let base: Table = toml::from_str(BASES[self.base]).expect("the bases parse");
        let mut root = Value::Table(base);
        let mut max_steps_set = false;
        for mutation in &self.mutations {
            let mut found = Vec::new();
            paths(&root, &mut Vec::new(), &mut found);
            let pick = |i: u16| found[i as usize % found.len()].clone();
            match mutation {
                Mutation::Set(i, num) => {
                    let path = pick(*i);
                    let value = num.value(key_of(&path));
                    if key_of(&path) == "max_steps" {
                        continue;
                    }
                    if let Some(slot) = at(&mut root, &path) {
                        *slot = value;
                    }
                }
                Mutation::SetOptional(i, num) => {
                    let (name, key) = OPTIONAL_KEYS[*i as usize % OPTIONAL_KEYS.len()];
                    let value = match key {
                        "name" => Value::String(format!("name {num:?}")),
                        "max_revolutions" | "max_order" | "fit_order" => match num {
                            Num::Integer(i) => Value::Integer(*i),
                            other => other.value(key),
                        },
                        _ => num.value(key),
                    };
                    if name == "defect" {
                        if let Some(Value::Array(defects)) = root.get_mut("defect") {
                            if let Some(Value::Table(first)) = defects.first_mut() {
                                first.insert(key.into(), value);
                            }
                        }
                    } else {
                        table(&mut root, name).insert(key.into(), value);
                    }
                }
                Mutation::WrongType(i, wrong) => {
                    let path = pick(*i);
                    if key_of(&path) == "max_steps" {
                        continue;
                    }
                    if let Some(slot) = at(&mut root, &path) {
                        *slot = wrong.value();
                    }
                }
                Mutation::Remove(i) => {
                    let path = pick(*i);
                    if key_of(&path) != "max_steps" {
                        remove(&mut root, &path);
                    }
                }
                Mutation::ExtraKey(i) => {
                    let tables: Vec<Vec<Step>> = found
                        .iter()
                        .filter(|p| matches!(at(&mut root.clone(), p), Some(Value::Table(_))))
                        .cloned()
                        .collect();
                    if let Some(path) = tables.get(*i as usize % tables.len().max(1)) {
                        if let Some(Value::Table(t)) = at(&mut root, path) {
                            t.insert("speed_kph".into(), float(80.0));
                        }
                    } else {
                        table(&mut root, "").insert("sped_kmh".into(), float(80.0));
                    }
                }
                Mutation::ExtraTable => {
                    table(&mut root, "train").insert("axles".into(), Value::Integer(4));
                }
                Mutation::Defects(defects) => {
                    let list = defects
                        .iter()
                        .enumerate()
                        .map(|(i, d)| d.table(i))
                        .collect();
                    table(&mut root, "").insert("defect".into(), Value::Array(list));
                }
                Mutation::Wheel(wheel) => {
                    table(&mut root, "").insert("wheel".into(), Value::Table(wheel.table()));
                }
                Mutation::Track(track) => {
                    table(&mut root, "").insert("track".into(), Value::Table(track.table()));
                }
                Mutation::Simulation(sim) => {
                    let t = table(&mut root, "simulation");
                    if let Some(step) = sim.time_step {
                        t.insert("time_step_us".into(), step.value("time_step_us"));
                    }
                    match &sim.revolutions {
                        Some(Revolutions::Count(n)) => {
                            t.insert("revolutions".into(), Value::Integer(*n));
                        }
                        Some(Revolutions::UntilPeriodic) => {
                            t.insert("revolutions".into(), Value::String("until-periodic".into()));
                        }
                        Some(Revolutions::Bogus) => {
                            t.insert("revolutions".into(), Value::String("forever".into()));
                        }
                        None => {}
                    }
                    if let Some(tolerance) = sim.periodic_tolerance {
                        t.insert(
                            "periodic_tolerance".into(),
                            tolerance.value("periodic_tolerance"),
                        );
                    }
                    if let Some(n) = sim.max_revolutions {
                        t.insert("max_revolutions".into(), Value::Integer(n));
                    }
                    if let Some(allow) = sim.allow_out_of_range {
                        t.insert("allow_out_of_range".into(), Value::Boolean(allow));
                    }
                    if let Some(steps) = sim.max_steps {
                        t.insert("max_steps".into(), Value::Integer(steps));
                        max_steps_set = true;
                    }
                }
                Mutation::Spectra(num) => {
                    table(&mut root, "spectra")
                        .insert("max_band_hz".into(), num.value("max_band_hz"));
                }
                Mutation::ModalWheel(modal) => {
                    let t = table(&mut root, "modal_wheel");
                    t.insert("frequency_limit_hz".into(), float(modal.frequency_limit));
                    t.insert("max_order".into(), Value::Integer(modal.max_order));
                    t.insert("element_size_mm".into(), float(modal.element_size));
                    match modal.hub % 4 {
                        0 => {}
                        1 => {
                            t.insert("hub".into(), Value::String("free".into()));
                        }
                        2 => {
                            t.insert("hub".into(), Value::String("mass".into()));
                            t.insert("hub_mass_kg".into(), float(300.0));
                        }
                        _ => {
                            t.insert("hub".into(), Value::String("mass".into()));
                        }
                    }
                    for (index, num) in &modal.overrides {
                        let key = MODAL_KEYS[*index as usize % MODAL_KEYS.len()];
                        t.insert(key.into(), num.value(key));
                    }
                }
            }
        }
        if !max_steps_set {
            if let Value::Table(top) = &mut root {
                let simulation = top
                    .entry("simulation".to_string())
                    .or_insert_with(|| Value::Table(Table::new()));
                if let Value::Table(simulation) = simulation {
                    simulation.insert("max_steps".into(), Value::Integer(MAX_STEPS));
                }
            }
        }
        root
    }

    /// The scenario file's text.
    pub fn text(&self) -> String {
        let document = self.document();
        let mut text = toml::to_string(&document).expect("a document serialises");
        if let Some((cut, byte)) = self.corrupt {
            let mut end = (text.len() as f64 * cut) as usize;
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            text.truncate(end);
            text.push(char::from(byte % 128));
        }
        text
    }

    /// Whether the text was corrupted (its error may name no key).
    pub fn corrupted(&self) -> bool {
        self.corrupt.is_some()
    }
}

/// Whether a message names a key or a table: a `[table]`, or a key a scenario may hold.
pub fn names_a_key(message: &str) -> bool {
    const OTHER_KEYS: &[&str] = &[
        "speed_kmh",
        "model",
        "kind",
        "file",
        "name",
        "revolutions",
        "max_revolutions",
        "fit_order",
        "form",
        "surface",
        "method",
        "numerator_si",
        "denominator_si",
        "beam",
        "foundation",
        "fit_criterion",
        "also",
        "position_mm",
        "hub",
        "section",
        "outline_mm",
        "contact_point_mm",
        "modes_file",
        "max_order",
        "allow_out_of_range",
        "max_steps",
        "static_load_kn",
    ];
    message.contains('[')
        || RANGES.iter().any(|r| message.contains(r.key))
        || OTHER_KEYS.iter().any(|k| message.contains(k))
}
