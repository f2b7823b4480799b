//! Contact-point receptances of wheel models as a CSV table, shared by `railnoise wheel` and
//! `railnoise wheel-modes`; the curves and their plot (Fig. 8) are `railnoise_plot::wheel`'s.

use std::f64::consts::TAU;

use anyhow::Result;

pub use railnoise_plot::wheel::{
    frequencies, modal_wheel_curves, paper_wheels, receptance_plot, WheelCurve,
};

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
