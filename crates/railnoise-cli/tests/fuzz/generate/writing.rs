//! Writing what was generated into a scenario: numbers and wrong values, defects, wheels,
//! tracks and the mutations of a whole document.

use super::document::*;
use super::*;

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
    pub(super) fn value(&self) -> Value {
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

/// The Fig. 6 coefficients of eq. (7), SI.
pub(super) const NUMERATOR: [f64; 4] = [3.28e-06, 0.0187, 23.6, 39700.0];
pub(super) const DENOMINATOR: [f64; 4] =
    [1770.0, 12_600_000.0, 7_870_000_000.0, 3_930_000_000_000.0];

/// The physical keys of `table-1` and `continuous`, at their Table 1 values.
pub(super) const TABLE_1: &[(&str, f64)] = &[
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

pub(super) const MODAL_KEYS: &[&str] = &[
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
    pub(super) fn table(&self, index: usize) -> Value {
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
    pub(super) fn table(&self) -> Table {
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
    pub(super) fn table(&self) -> Table {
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
