//! Rows of the tables a study writes, in people's units: a sweep point (`sweep.csv`), a band
//! (`equivalent_roughness.csv`, `sweep_bands.csv`), and which steps of a time history to keep.

use serde::{Deserialize, Serialize};

use crate::interaction::TimeHistory;
use crate::roughness::RoughnessBand;
use crate::study::SweepPoint;

/// A level that exists only when finite (a band without a harmonic has −∞ dB).
fn finite(value: f64) -> Option<f64> {
    value.is_finite().then_some(value)
}

/// A table cell: Rust's shortest round-trip form of the number, empty where none exists.
fn cell(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

/// One one-third-octave band of a revolution's spectra.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BandRow {
    /// Nominal mid-band frequency \[Hz\].
    pub band_hz: f64,
    /// Wavelength V/f at the exact mid-band frequency \[m\].
    pub wavelength_m: f64,
    /// Contact-force fluctuation [dB re 1 N].
    pub force_db: Option<f64>,
    /// Equivalent roughness, eq. (10) [dB re 1 µm].
    pub req_db: Option<f64>,
    /// The defect input x₀ [dB re 1 µm].
    pub x0_db: Option<f64>,
}

impl BandRow {
    /// The column names, in order.
    pub const COLUMNS: [&'static str; 5] =
        ["band_hz", "wavelength_m", "force_db", "req_db", "x0_db"];

    /// The row as the tables write it, in the order of [`BandRow::COLUMNS`].
    pub fn cells(&self) -> [String; 5] {
        [
            self.band_hz.to_string(),
            self.wavelength_m.to_string(),
            cell(self.force_db),
            cell(self.req_db),
            cell(self.x0_db),
        ]
    }

    /// The row of a band.
    pub fn of(band: &RoughnessBand) -> Self {
        BandRow {
            band_hz: band.band.nominal,
            wavelength_m: band.wavelength,
            force_db: finite(band.force_db()),
            req_db: finite(band.equivalent_roughness_db()),
            x0_db: finite(band.trajectory_db()),
        }
    }
}

/// One row of `sweep.csv`: a case at one speed and load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// The case's label.
    pub defect: String,
    /// Train speed [km/h].
    pub speed_kmh: f64,
    /// Static wheel load \[kN\].
    pub load_kn: f64,
    /// Largest contact force \[kN\].
    pub peak_force_kn: f64,
    /// Peak force over the static load.
    pub peak_ratio: f64,
    /// Smallest contact force \[kN\].
    pub min_force_kn: f64,
    /// Number of losses of contact.
    pub loss_of_contact_count: usize,
    /// Total time out of contact \[ms\].
    pub time_out_of_contact_ms: f64,
    /// When the peak force occurs \[ms\].
    pub peak_time_ms: f64,
    /// Number of impacts (re-contacts after a loss of contact).
    pub impact_count: usize,
    /// Start of the first loss of contact \[ms\], if any.
    pub first_loss_of_contact_ms: Option<f64>,
    /// RK4 step \[µs\].
    pub time_step_us: f64,
    /// Overall force level over 20–5000 Hz [dB re 1 N].
    pub force_db_20_5000_hz: Option<f64>,
    /// Overall equivalent roughness over 20–5000 Hz [dB re 1 µm].
    pub req_db_20_5000_hz: Option<f64>,
    /// Overall input x₀ over 20–5000 Hz [dB re 1 µm].
    pub x0_db_20_5000_hz: Option<f64>,
}

impl SweepRow {
    /// The column names, in order.
    pub const COLUMNS: [&'static str; 15] = [
        "defect",
        "speed_kmh",
        "load_kn",
        "peak_force_kn",
        "peak_ratio",
        "min_force_kn",
        "loss_of_contact_count",
        "time_out_of_contact_ms",
        "peak_time_ms",
        "impact_count",
        "first_loss_of_contact_ms",
        "time_step_us",
        "force_db_20_5000_hz",
        "req_db_20_5000_hz",
        "x0_db_20_5000_hz",
    ];

    /// The row as `sweep.csv` writes it: numbers in Rust's shortest round-trip form, an empty
    /// cell where a value does not exist.
    pub fn cells(&self) -> [String; 15] {
        [
            self.defect.clone(),
            self.speed_kmh.to_string(),
            self.load_kn.to_string(),
            self.peak_force_kn.to_string(),
            self.peak_ratio.to_string(),
            self.min_force_kn.to_string(),
            self.loss_of_contact_count.to_string(),
            self.time_out_of_contact_ms.to_string(),
            self.peak_time_ms.to_string(),
            self.impact_count.to_string(),
            cell(self.first_loss_of_contact_ms),
            self.time_step_us.to_string(),
            cell(self.force_db_20_5000_hz),
            cell(self.req_db_20_5000_hz),
            cell(self.x0_db_20_5000_hz),
        ]
    }

    /// The row of a sweep point.
    pub fn of(point: &SweepPoint) -> Self {
        let s = &point.summary;
        let overall = &point.spectra.overall;
        SweepRow {
            defect: point.defect.clone(),
            speed_kmh: point.speed_kmh,
            load_kn: point.load_kn,
            peak_force_kn: s.peak_force / 1e3,
            peak_ratio: s.peak_ratio(),
            min_force_kn: s.min_force / 1e3,
            loss_of_contact_count: s.loss_of_contact_count(),
            time_out_of_contact_ms: s.time_out_of_contact() * 1e3,
            peak_time_ms: s.peak_time * 1e3,
            impact_count: s.impacts.len(),
            first_loss_of_contact_ms: s.losses_of_contact.first().map(|l| l.start * 1e3),
            time_step_us: point.time_step * 1e6,
            force_db_20_5000_hz: finite(overall.force_db),
            req_db_20_5000_hz: finite(overall.equivalent_roughness_db),
            x0_db_20_5000_hz: finite(overall.trajectory_db),
        }
    }
}

/// Default most rows of a time history written per case: a revolution at 80 km/h (about
/// 24 000 steps) is written whole, one at 5 km/h (390 000 steps) is thinned 8 times.
pub const DEFAULT_HISTORY_ROWS: usize = 50_000;

/// Which steps of a time history an output keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum HistoryRows {
    /// Every step.
    Full,
    /// At most this many rows: every k-th step with k the smallest that fits, plus the step
    /// of the peak force, so that the largest force is always in the table.
    Decimated {
        /// Most rows.
        max_rows: usize,
    },
    /// None.
    None,
}

impl Default for HistoryRows {
    fn default() -> Self {
        HistoryRows::Decimated {
            max_rows: DEFAULT_HISTORY_ROWS,
        }
    }
}

impl HistoryRows {
    /// The steps to keep of a time history, in increasing order (the peak-force step among them).
    pub fn of_history(self, history: &TimeHistory) -> Vec<usize> {
        let peak = history
            .contact_force
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(i, _)| i);
        self.indices(history.len(), peak)
    }

    /// The indices to keep of a history of `len` steps whose peak force is at `peak_index`,
    /// in increasing order.
    pub fn indices(self, len: usize, peak_index: usize) -> Vec<usize> {
        match self {
            HistoryRows::Full => (0..len).collect(),
            HistoryRows::None => Vec::new(),
            HistoryRows::Decimated { max_rows } if len <= max_rows => (0..len).collect(),
            HistoryRows::Decimated { max_rows } => {
                // One row is kept back for the peak, so that the limit holds with it.
                let stride = len.div_ceil(max_rows.saturating_sub(1).max(1)).max(1);
                let mut rows: Vec<usize> = (0..len).step_by(stride).collect();
                if peak_index < len && !peak_index.is_multiple_of(stride) {
                    let at = rows.partition_point(|&i| i < peak_index);
                    rows.insert(at, peak_index);
                }
                rows
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_limit_and_the_peak() {
        let rows = HistoryRows::Decimated { max_rows: 1000 };
        assert_eq!(
            rows.indices(1000, 5).len(),
            1000,
            "short histories are written whole"
        );
        for (len, peak) in [(389_000, 123_457), (50_001, 0), (1_000_000, 999_999)] {
            let kept = rows.indices(len, peak);
            assert!(kept.len() <= 1000, "{len}: {} rows", kept.len());
            assert!(kept.contains(&peak) && kept[0] == 0);
            assert!(kept.windows(2).all(|w| w[0] < w[1]));
        }
        assert!(HistoryRows::None.indices(10, 3).is_empty());
        assert_eq!(HistoryRows::Full.indices(4, 3), vec![0, 1, 2, 3]);
    }
}
