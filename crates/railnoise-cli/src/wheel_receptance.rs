//! Contact-point receptances of wheel models as a CSV table and a plot (Fig. 8), shared by
//! `railnoise wheel` and `railnoise wheel-modes`.

use std::f64::consts::TAU;

use anyhow::Result;
use num_complex::Complex64;
use railnoise::spectrum::log_spaced;
use railnoise::wheel::modal::{ContactDirection, ModalWheel};
use railnoise::wheel::LumpedWheel;

use crate::plot::{receptance_figure, Figure, ReceptanceCurve, Stroke};

/// One wheel receptance to tabulate and draw.
pub struct WheelCurve<'a> {
    /// Legend entry.
    pub label: String,
    /// Column prefix in the CSV, e.g. `two_mass`.
    pub key: String,
    /// The receptance [m/N] at angular frequency ω [rad/s].
    pub receptance: Box<dyn Fn(f64) -> Complex64 + 'a>,
    /// Line style.
    pub stroke: Stroke,
}

/// The lumped wheels of the paper: Fig. 7 and Fig. 15.
pub fn paper_wheels<'a>() -> Vec<WheelCurve<'a>> {
    let (two, three) = (LumpedWheel::two_mass(), LumpedWheel::three_mass());
    vec![
        WheelCurve {
            label: "two-mass wheel (Fig. 7)".into(),
            key: "two_mass".into(),
            receptance: Box::new(move |w| two.receptance(w)),
            stroke: Stroke::Dashed,
        },
        WheelCurve {
            label: "three-mass wheel (Fig. 15)".into(),
            key: "three_mass".into(),
            receptance: Box::new(move |w| three.receptance(w)),
            stroke: Stroke::Dashed,
        },
    ]
}

/// The modal wheel's radial and axial point receptances.
pub fn modal_wheel_curves(wheel: &ModalWheel) -> Vec<WheelCurve<'_>> {
    use ContactDirection::{Axial, Radial};
    vec![
        WheelCurve {
            label: "finite-element wheel, radial".into(),
            key: "finite_element_radial".into(),
            receptance: Box::new(move |w| wheel.receptance(w, Radial, Radial)),
            stroke: Stroke::Solid,
        },
        WheelCurve {
            label: "finite-element wheel, axial".into(),
            key: "finite_element_axial".into(),
            receptance: Box::new(move |w| wheel.receptance(w, Axial, Axial)),
            stroke: Stroke::Solid,
        },
    ]
}

/// Frequencies of the tables: 10 Hz to 10 kHz, 200 per decade (the lightly damped peaks of a
/// modal wheel are a few hertz wide).
pub fn frequencies() -> Vec<f64> {
    log_spaced(10.0, 10_000.0, 200)
}

/// `frequency_hz` then, for each curve, `<key>_abs_m_per_n` and `<key>_phase_deg`.
pub fn receptance_csv(curves: &[WheelCurve]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["frequency_hz".to_string()];
    for c in curves {
        header.push(format!("{}_abs_m_per_n", c.key));
        header.push(format!("{}_phase_deg", c.key));
    }
    writer.write_record(&header)?;
    for f in frequencies() {
        let mut row = vec![f.to_string()];
        for c in curves {
            let h = (c.receptance)(TAU * f);
            row.push(h.norm().to_string());
            row.push(h.arg().to_degrees().to_string());
        }
        writer.write_record(&row)?;
    }
    Ok(writer.into_inner()?)
}

/// Magnitude and phase against log frequency, like Fig. 8.
pub fn receptance_plot(curves: &[WheelCurve]) -> Result<Figure> {
    let f = frequencies();
    let drawn: Vec<ReceptanceCurve> = curves
        .iter()
        .map(|c| ReceptanceCurve {
            label: c.label.clone(),
            values: f.iter().map(|&v| (c.receptance)(TAU * v)).collect(),
            stroke: c.stroke,
        })
        .collect();
    receptance_figure(
        "Wheel receptance at the contact point (Fig. 8)",
        &f,
        &drawn,
        true,
    )
}
