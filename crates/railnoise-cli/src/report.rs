//! The outputs of a run in people's units: the summary table, summary.json, the time-history
//! CSV and its plot.

use anyhow::Result;
use railnoise::study::{CaseOutcome, CaseSummary, HistoryRows};

/// The summary of one case as JSON, keys carrying their units.
pub fn summary_json(outcome: &CaseOutcome) -> Result<serde_json::Value> {
    Ok(serde_json::to_value(CaseSummary::of(outcome))?)
}

/// One row of the summary table: its label and how to fill a case's cell.
type TableRow = (&'static str, Box<dyn Fn(&CaseOutcome) -> String>);

/// The summary table printed by `railnoise run`: one row per quantity, one column per case.
pub fn summary_table(outcomes: &[CaseOutcome]) -> String {
    let fmt_losses = |o: &CaseOutcome| {
        let s = &o.response.summary;
        if s.losses_of_contact.is_empty() {
            "none".to_string()
        } else {
            s.losses_of_contact
                .iter()
                .map(|l| format!("{:.3}–{:.3}", l.start * 1e3, l.end * 1e3))
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    let rows: Vec<TableRow> = vec![
        ("defect", Box::new(|o| o.case.label.clone())),
        (
            "speed [km/h]",
            Box::new(|o| format!("{:.1}", o.speed * 3.6)),
        ),
        (
            "static load W [kN]",
            Box::new(|o| format!("{:.1}", o.response.summary.static_load / 1e3)),
        ),
        (
            "peak force [kN]",
            Box::new(|o| format!("{:.2}", o.response.summary.peak_force / 1e3)),
        ),
        (
            "peak time [ms]",
            Box::new(|o| format!("{:.3}", o.response.summary.peak_time * 1e3)),
        ),
        (
            "peak / W",
            Box::new(|o| format!("{:.3}", o.response.summary.peak_ratio())),
        ),
        (
            "minimum force [kN]",
            Box::new(|o| format!("{:.2}", o.response.summary.min_force / 1e3)),
        ),
        (
            "losses of contact",
            Box::new(|o| o.response.summary.loss_of_contact_count().to_string()),
        ),
        ("  intervals [ms]", Box::new(fmt_losses)),
        (
            "time out of contact [ms]",
            Box::new(|o| format!("{:.3}", o.response.summary.time_out_of_contact() * 1e3)),
        ),
        (
            "impacts (re-contacts after a loss)",
            Box::new(|o| o.response.summary.impacts.len().to_string()),
        ),
        (
            "  re-contact peaks [kN]",
            Box::new(|o| {
                let peaks: Vec<String> = o
                    .response
                    .summary
                    .impacts
                    .iter()
                    .map(|i| format!("{:.1}", i.peak_force / 1e3))
                    .collect();
                if peaks.is_empty() {
                    "none".to_string()
                } else {
                    peaks.join(", ")
                }
            }),
        ),
        (
            "track fit error [dB]",
            Box::new(|o| {
                o.case
                    .track
                    .fit
                    .as_ref()
                    .map_or("not fitted".to_string(), |f| {
                        format!(
                            "{:.2} max, {:.2} rms",
                            f.report.max_error_db, f.report.rms_error_db
                        )
                    })
            }),
        ),
        (
            "time step [µs]",
            Box::new(|o| format!("{:.3}", o.response.time_step * 1e6)),
        ),
        ("RK4 steps", Box::new(|o| o.response.steps.to_string())),
    ];
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|(_, f)| outcomes.iter().map(f).collect())
        .collect();
    let label_width = rows
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    let column_width: Vec<usize> = (0..outcomes.len())
        .map(|c| {
            cells
                .iter()
                .map(|r| r[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut table = String::new();
    for ((label, _), row) in rows.iter().zip(&cells) {
        table.push_str(&format!("{label:<label_width$}"));
        for (cell, width) in row.iter().zip(&column_width) {
            table.push_str(&format!("  {cell:>width$}"));
        }
        table.push('\n');
    }
    table
}

/// The time histories of all cases as CSV (SI units, one row per kept step).
pub fn time_history_csv(outcomes: &[CaseOutcome], rows: HistoryRows) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "defect",
        "time_s",
        "contact_force_n",
        "wheel_displacement_m",
        "rail_displacement_m",
        "trajectory_m",
        "gap_m",
        "wheel_velocity_m_per_s",
    ])?;
    for outcome in outcomes {
        let Some(h) = outcome.response.history.as_ref() else {
            continue;
        };
        for i in rows.of_history(h) {
            writer.write_record([
                outcome.case.label.clone(),
                h.time[i].to_string(),
                h.contact_force[i].to_string(),
                h.wheel_displacement[i].to_string(),
                h.rail_displacement[i].to_string(),
                h.trajectory[i].to_string(),
                h.gap[i].to_string(),
                h.wheel_velocity[i].to_string(),
            ])?;
        }
    }
    Ok(writer.into_inner()?)
}
