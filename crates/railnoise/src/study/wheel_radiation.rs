//! The wheel's modal radiation: σ and power of every finite-element mode in every band, by
//! the axisymmetric boundary elements of [`crate::radiation`], into the rows of the table that
//! caches it ([`crate::vibration::WheelRadiationTable`], `radiation.json`).

use num_complex::Complex64;

use crate::error::{Error, Result};
use crate::radiation::{Meridian, ModalRadiation, RadiationSettings, RingRadiator};
use crate::spectrum::Band;
use crate::vibration::WheelRadiationRow;
use crate::wheel::{ModalWheel, WheelMode};

/// The wheel's surface as a meridian: the boundary of the finite-element section through
/// its surface nodes, with the bore.
///
/// # Errors
/// [`Error::ModalData`] when the wheel has no surface nodes or a mode has no surface shape
/// (modes from a file without them); [`Error::RadiatingBoundary`] for a boundary that is
/// not a simple loop.
pub fn wheel_meridian(wheel: &ModalWheel) -> Result<Meridian> {
    if wheel.surface_nodes.len() < 3 {
        return Err(Error::ModalData {
            message: format!(
                "the wheel's radiation needs its surface: surface_nodes_m has {} points, at least 3 are needed",
                wheel.surface_nodes.len()
            ),
        });
    }
    if let Some(i) = wheel
        .modes
        .iter()
        .position(|m| m.surface_shape.len() != wheel.surface_nodes.len())
    {
        return Err(Error::ModalData {
            message: format!(
                "the wheel's radiation needs every mode's surface shape: mode {i} has {} values for {} surface nodes",
                wheel.modes[i].surface_shape.len(),
                wheel.surface_nodes.len()
            ),
        });
    }
    Meridian::new(&wheel.surface_nodes)
}

/// The surface velocity of `mode` at unit modal velocity, `[axial, radial]` per surface node.
fn surface_velocity(mode: &WheelMode) -> Vec<[Complex64; 2]> {
    mode.surface_shape
        .iter()
        .map(|&[u, w, _]| [Complex64::new(w, 0.0), Complex64::new(u, 0.0)])
        .collect()
}

/// The radiation of every mode of `wheel` in every band, rows mode by mode, bands ascending
/// within a mode. Each band meshes the surface once and factors every order present on it;
/// the bands run in parallel (with the `parallel` feature), calling `progress` as each ends.
///
/// # Errors
/// Those of [`wheel_meridian`]; invalid settings; a boundary-element solve that fails.
pub fn wheel_radiation(
    wheel: &ModalWheel,
    settings: &RadiationSettings,
    bands: &[Band],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<WheelRadiationRow>> {
    settings.medium.validate()?;
    let meridian = wheel_meridian(wheel)?;
    let mut orders: Vec<usize> = wheel.modes.iter().map(|m| m.order as usize).collect();
    orders.sort_unstable();
    orders.dedup();
    if orders.is_empty() {
        return Ok(Vec::new());
    }
    let velocities: Vec<_> = wheel.modes.iter().map(surface_velocity).collect();
    let options = settings.wheel_boundary_elements();
    // Highest band first: it costs most, and starting it first keeps both cores busy.
    let mut order_of_work: Vec<usize> = (0..bands.len()).collect();
    order_of_work.reverse();
    let per_band = super::map_in_order(&order_of_work, |&b| {
        let radiators = RingRadiator::orders(
            &meridian,
            &orders,
            bands[b].centre,
            &settings.medium,
            &options,
        )?;
        let by_mode = wheel
            .modes
            .iter()
            .zip(&velocities)
            .map(|(mode, velocity)| {
                let at = orders.binary_search(&(mode.order as usize)).expect("order");
                radiators[at].modal(velocity)
            })
            .collect::<Result<Vec<ModalRadiation>>>();
        progress();
        by_mode
    })?;
    let mut rows = Vec::with_capacity(wheel.modes.len() * bands.len());
    for (index, mode) in wheel.modes.iter().enumerate() {
        for (b, band) in bands.iter().enumerate() {
            let radiation = per_band[bands.len() - 1 - b][index];
            rows.push(row(index, mode, band, &radiation));
        }
    }
    Ok(rows)
}

fn row(index: usize, mode: &WheelMode, band: &Band, r: &ModalRadiation) -> WheelRadiationRow {
    WheelRadiationRow {
        n: mode.order,
        family: mode.family,
        nodal_circles: mode.nodal_circles,
        frequency_hz: mode.natural_frequency,
        band_hz: band.nominal,
        sigma: r.efficiency,
        sigma_axial: r.efficiency_axial,
        sigma_radial: r.efficiency_radial,
        mode: index,
        power_w: r.power,
        power_axial_w: r.power_axial,
        power_radial_w: r.power_radial,
    }
}
