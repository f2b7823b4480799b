//! The sound power per vehicle L_W,0 of each physical source (Annex II 2.3.2): rolling noise
//! with impact and squeal, bridge noise, traction and aerodynamic noise.

use serde::Serialize;

use crate::cnossos::bands::{band_sum, energy, level, BandLevels, WavelengthTable, BANDS};
use crate::cnossos::tables::SourceHeight;
use crate::cnossos::Coefficients;
use crate::error::{Error, Result};
use crate::units::{require_non_negative, require_positive, Unit, KMH};

/// Joint density of Table G-4, one joint, switch or crossing per 100 m [1/m] (eq. 2.3.12).
pub const REFERENCE_JOINT_DENSITY: f64 = 0.01;

/// Speed above which aerodynamic noise is counted, 200 km/h [m/s] (Annex II 2.3.2).
pub const AERODYNAMIC_THRESHOLD_SPEED: f64 = 200.0 * KMH;

/// Lowest speed at which the total effective roughness is evaluated in the text in force,
/// 50 km/h [m/s] (Annex II 2.3.2 as amended by (EU) 2021/1226); the 2015 set has no floor.
pub const ROUGHNESS_SPEED_FLOOR: f64 = 50.0 * KMH;

/// The same floor for trams and light metro, 30 km/h [m/s].
pub const TRAM_ROUGHNESS_SPEED_FLOOR: f64 = 30.0 * KMH;

/// Traction noise per vehicle (Table G-5 or a catalogue's), source A and source B [dB re 1 pW].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Traction {
    /// At constant speed (valid for acceleration and deceleration too), [A, B].
    pub constant: [BandLevels; 2],
    /// Idling, [A, B].
    pub idling: [BandLevels; 2],
}

/// Aerodynamic noise per vehicle (eqs. 2.3.13, 2.3.14): L_W,0(V) = L_W,0(V₀) + α log₁₀(V/V₀),
/// counted above 200 km/h.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Aerodynamic {
    /// The sound power at the reference speed, [A, B] [dB re 1 pW].
    pub reference: [BandLevels; 2],
    /// The reference speed V₀ [m/s] (300 km/h in Table G-6).
    pub reference_speed: f64,
    /// The speed exponent α per band, the same for both heights (50 in Table G-6).
    pub alpha: f64,
}

/// A vehicle type: what Annex II 2.3.2 takes from the vehicle (Table 2.3.a).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Vehicle {
    /// Axles per vehicle, N_a.
    pub axles: u32,
    /// Wheel roughness L_r,VEH per wavelength band (Table G-1) [dB re 1 µm].
    pub wheel_roughness: WavelengthTable,
    /// Contact filter A3 per wavelength band (Table G-2) \[dB\].
    pub contact_filter: WavelengthTable,
    /// Vehicle transfer L_H,VEH (Table G-3) \[dB\].
    pub wheel_transfer: BandLevels,
    /// Superstructure transfer L_H,VEH,SUP (eq. 2.3.10; the directive's only row is 0 dB, for
    /// freight wagons); `None` for no superstructure term.
    pub superstructure_transfer: Option<BandLevels>,
    /// Traction noise, `None` for an unpowered vehicle.
    pub traction: Option<Traction>,
    /// Aerodynamic noise, `None` to leave it out.
    pub aerodynamic: Option<Aerodynamic>,
    /// A tram or light-metro vehicle: the roughness speed floor of the text in force is
    /// 30 km/h instead of 50 km/h.
    pub tram: bool,
}

/// Bridge noise: a constant added to rolling noise (the 2015 text, C_bridge) or a source of
/// its own from a transfer function (eq. 2.3.18 of the text in force).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Bridge {
    /// No bridge.
    None,
    /// C_bridge \[dB\], added to the rolling noise in every band (2015 text: 1 dB for concrete
    /// or masonry, 4 dB for steel with ballast; the workbook gives it per case).
    Constant(f64),
    /// L_H,BRIDGE (Table G-7 of the text in force): L_W,0,bridge = L_R,TOT + L_H,BRIDGE +
    /// 10 log₁₀ N_a, at source A.
    Transfer(BandLevels),
}

/// Impact noise from rail joints, switches and crossings (eqs. 2.3.11, 2.3.12).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Impact {
    /// L_R,IMPACT-SINGLE per wavelength band, for one joint per 100 m (Table G-4) [dB re 1 µm].
    pub roughness: WavelengthTable,
    /// Joint density n_l [1/m]; the impact roughness is raised by 10 log₁₀(n_l / 0.01 m⁻¹).
    pub joint_density: f64,
}

/// A track section: what Annex II 2.3.2 takes from the track (Table 2.3.b).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Track {
    /// Rail roughness L_r,TR per wavelength band (Table G-1) [dB re 1 µm].
    pub rail_roughness: WavelengthTable,
    /// Track transfer L_H,TR (Table G-3) \[dB\].
    pub track_transfer: BandLevels,
    /// Impact noise, `None` on continuously welded track.
    pub impact: Option<Impact>,
    /// Bridge noise.
    pub bridge: Bridge,
    /// Curve-squeal excess added to rolling noise in every band \[dB\] ([`squeal_excess_db`]).
    pub squeal_db: f64,
}

/// The curve-squeal excess of the text in force \[dB\] (Annex II 2.3.2 as amended by (EU)
/// 2021/1226, as read by the reference implementations consulted, docs/cnossos.md): for
/// trains 8 dB on curves of radius R ≤ 300 m and 5 dB for 300 m < R ≤ 500 m; for trams 5 dB
/// for R ≤ 200 m; none otherwise. A radius that is not positive is refused.
///
/// # Errors
/// [`Error::OutOfRange`] for a radius that is not positive and finite.
pub fn squeal_excess_db(radius: f64, tram: bool) -> Result<f64> {
    require_positive("curve radius", radius, Unit::M)?;
    Ok(match (tram, radius) {
        (true, r) if r <= 200.0 => 5.0,
        (true, _) => 0.0,
        (false, r) if r <= 300.0 => 8.0,
        (false, r) if r <= 500.0 => 5.0,
        _ => 0.0,
    })
}

/// How a vehicle runs on the section (Annex II 2.3.2: constant speed, or idling).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Operation {
    /// Running at a speed V [m/s] with a flow of Q vehicles per second [1/s]: line density
    /// Q/V (eq. 2.3.2's 10 log₁₀(Q / 1000 v) with Q per hour and v in km/h).
    Constant {
        /// Speed V [m/s].
        speed: f64,
        /// Vehicles per second Q [1/s].
        flow: f64,
    },
    /// Standing with its engines idling for T_idle within T_ref on a section of length L:
    /// 10 log₁₀(T_idle / (T_ref L)) (eq. 2.3.4); only traction noise.
    Idling {
        /// Idling time T_idle \[s\].
        idling_time: f64,
        /// Reference time T_ref \[s\].
        reference_time: f64,
        /// Length of the section L \[m\].
        section_length: f64,
    },
}

impl Operation {
    /// The line-density term of eqs. 2.3.2 and 2.3.4 [dB re 1 vehicle/m]; −∞ for no flow.
    ///
    /// # Errors
    /// [`Error::OutOfRange`]: a speed, reference time or length that is not positive, a flow
    /// or idling time that is negative, anything not finite.
    pub fn density_db(&self) -> Result<f64> {
        match *self {
            Operation::Constant { speed, flow } => {
                require_positive("speed", speed, Unit::M_PER_S)?;
                require_non_negative("flow", flow, Unit::new("1/s", 1.0))?;
                Ok(level(flow / speed))
            }
            Operation::Idling {
                idling_time,
                reference_time,
                section_length,
            } => {
                require_non_negative("idling time", idling_time, Unit::S)?;
                require_positive("reference time", reference_time, Unit::S)?;
                require_positive("section length", section_length, Unit::M)?;
                Ok(level(idling_time / (reference_time * section_length)))
            }
        }
    }
}

/// The sound power per vehicle L_W,0 of each source, before directivity and flow
/// [dB re 1 pW]; −∞ where a source is silent.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehiclePower {
    /// Total effective roughness L_R,TOT at the bands, impact included (eqs. 2.3.7, 2.3.11)
    /// [dB re 1 µm].
    pub roughness: BandLevels,
    /// Rolling noise through the track, L_R,TOT + L_H,TR + 10 log₁₀ N_a (eq. 2.3.8).
    pub track: BandLevels,
    /// Rolling noise through the vehicle, L_R,TOT + L_H,VEH + 10 log₁₀ N_a (eq. 2.3.9).
    pub vehicle: BandLevels,
    /// Rolling noise through the superstructure, L_R,TOT + L_H,VEH,SUP + 10 log₁₀ N_a
    /// (eq. 2.3.10).
    pub superstructure: BandLevels,
    /// Rolling noise at source A: the three above summed, plus squeal and the 2015 C_bridge.
    pub rolling: BandLevels,
    /// Bridge noise of the text in force at source A (eq. 2.3.18).
    pub bridge: BandLevels,
    /// Traction noise, [A, B].
    pub traction: [BandLevels; 2],
    /// Aerodynamic noise, [A, B].
    pub aerodynamic: [BandLevels; 2],
}

impl VehiclePower {
    /// Every source at one height summed band by band [dB re 1 pW].
    pub fn at(&self, height: SourceHeight) -> BandLevels {
        let h = height.index();
        let mut total = band_sum(&self.traction[h], &self.aerodynamic[h]);
        if height == SourceHeight::A {
            total = band_sum(&total, &band_sum(&self.rolling, &self.bridge));
        }
        total
    }
}

const SILENT: BandLevels = [f64::NEG_INFINITY; BANDS];

/// The sound power per vehicle of each source (Annex II 2.3.2).
///
/// Rolling noise (eqs. 2.3.7–2.3.10): the rail and wheel roughness read at λ = V/f, summed
/// in energy, plus A3; the impact roughness (eq. 2.3.12) is energy-added **after** A3
/// (eq. 2.3.11, no contact filter applies to it); through the track, vehicle and
/// superstructure transfer functions, + 10 log₁₀ N_a. In the text in force the roughness is
/// read at max(V, 50 km/h) (30 km/h for trams); the 2015 set reads it at V. Squeal and a
/// constant C_bridge are added to rolling noise. Traction noise is the vehicle's spectrum for
/// the operation; aerodynamic noise counts above 200 km/h. An idling vehicle has traction
/// noise only.
///
/// # Errors
/// [`Error::OutOfRange`]: no axles, a speed that is not positive, a negative joint density,
/// a reference speed of aerodynamic noise that is not positive; anything not finite.
pub fn vehicle_power(
    vehicle: &Vehicle,
    track: &Track,
    operation: &Operation,
    coefficients: Coefficients,
) -> Result<VehiclePower> {
    if vehicle.axles == 0 {
        return Err(Error::OutOfRange {
            parameter: "axles".into(),
            value: 0.0,
            unit: Unit::new("", 1.0),
            allowed: crate::error::Allowed::Text("at least 1".into()),
        });
    }
    operation.density_db()?;
    let mut power = VehiclePower {
        roughness: SILENT,
        track: SILENT,
        vehicle: SILENT,
        superstructure: SILENT,
        rolling: SILENT,
        bridge: SILENT,
        traction: [SILENT; 2],
        aerodynamic: [SILENT; 2],
    };
    let speed = match *operation {
        Operation::Constant { speed, .. } => Some(speed),
        Operation::Idling { .. } => None,
    };
    if let Some(traction) = &vehicle.traction {
        power.traction = if speed.is_some() {
            traction.constant
        } else {
            traction.idling
        };
    }
    let Some(speed) = speed else {
        return Ok(power);
    };
    let roughness_speed = match coefficients {
        Coefficients::Directive2015 => speed,
        Coefficients::InForce if vehicle.tram => speed.max(TRAM_ROUGHNESS_SPEED_FLOOR),
        Coefficients::InForce => speed.max(ROUGHNESS_SPEED_FLOOR),
    };
    let rail = track.rail_roughness.at_speed(roughness_speed);
    let wheel = vehicle.wheel_roughness.at_speed(roughness_speed);
    let filter = vehicle.contact_filter.at_speed(roughness_speed);
    let mut total: BandLevels =
        std::array::from_fn(|i| level(energy(rail[i]) + energy(wheel[i])) + filter[i]);
    if let Some(impact) = &track.impact {
        require_non_negative("joint density", impact.joint_density, Unit::new("1/m", 1.0))?;
        let raise = level(impact.joint_density / REFERENCE_JOINT_DENSITY);
        let single = impact.roughness.at_speed(roughness_speed);
        total = std::array::from_fn(|i| level(energy(total[i]) + energy(single[i] + raise)));
    }
    let axles = level(f64::from(vehicle.axles));
    let through = |transfer: &BandLevels| -> BandLevels {
        std::array::from_fn(|i| total[i] + transfer[i] + axles)
    };
    power.roughness = total;
    power.track = through(&track.track_transfer);
    power.vehicle = through(&vehicle.wheel_transfer);
    if let Some(superstructure) = &vehicle.superstructure_transfer {
        power.superstructure = through(superstructure);
    }
    let excess = track.squeal_db
        + match track.bridge {
            Bridge::Constant(c) => c,
            _ => 0.0,
        };
    power.rolling = std::array::from_fn(|i| {
        level(energy(power.track[i]) + energy(power.vehicle[i]) + energy(power.superstructure[i]))
            + excess
    });
    if let Bridge::Transfer(transfer) = &track.bridge {
        power.bridge = through(transfer);
    }
    if let Some(aero) = &vehicle.aerodynamic {
        require_positive(
            "aerodynamic reference speed",
            aero.reference_speed,
            Unit::M_PER_S,
        )?;
        if speed > AERODYNAMIC_THRESHOLD_SPEED {
            let raise = aero.alpha * (speed / aero.reference_speed).log10();
            power.aerodynamic = aero.reference.map(|band| band.map(|l| l + raise));
        }
    }
    Ok(power)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn squeal_by_radius() {
        assert_eq!(squeal_excess_db(250.0, false).unwrap(), 8.0);
        assert_eq!(squeal_excess_db(300.0, false).unwrap(), 8.0);
        assert_eq!(squeal_excess_db(450.0, false).unwrap(), 5.0);
        assert_eq!(squeal_excess_db(800.0, false).unwrap(), 0.0);
        assert_eq!(squeal_excess_db(150.0, true).unwrap(), 5.0);
        assert_eq!(squeal_excess_db(250.0, true).unwrap(), 0.0);
        assert!(squeal_excess_db(0.0, false).is_err());
    }

    #[test]
    fn density_terms() {
        // 10 vehicles an hour at 120 km/h: 10 log₁₀(10 / 120 000) = −40.79 dB (eq. 2.3.2 in
        // its own units); 1 h of idling in 12 h on 100 m: 10 log₁₀(1/1200) = −30.79 dB.
        // 1e-9: the rounding of the unit conversions.
        let running = Operation::Constant {
            speed: 120.0 * KMH,
            flow: 10.0 / 3600.0,
        };
        let expected = 10.0 * (10.0f64 / (1000.0 * 120.0)).log10();
        assert!((running.density_db().unwrap() - expected).abs() < 1e-9);
        let idling = Operation::Idling {
            idling_time: 3600.0,
            reference_time: 12.0 * 3600.0,
            section_length: 100.0,
        };
        assert!((idling.density_db().unwrap() - 10.0 * (1.0f64 / 1200.0).log10()).abs() < 1e-9);
        let stopped = Operation::Constant {
            speed: 0.0,
            flow: 1.0,
        };
        assert!(stopped.density_db().is_err());
    }
}
