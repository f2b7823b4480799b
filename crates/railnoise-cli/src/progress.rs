//! Progress bars on standard error.

use indicatif::{ProgressBar, ProgressStyle};

/// A bar over `total` steps drawn with `template`; hidden (counting, drawing nothing) unless
/// `show`, for callers that want the numbers only.
pub fn bar(total: usize, template: &str, show: bool) -> ProgressBar {
    let bar = if show {
        ProgressBar::new(total as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.with_style(ProgressStyle::with_template(template).expect("the progress template is valid"))
}

/// A bar over `total` steps named `what`, with the time elapsed and to go.
pub fn counting(total: usize, what: &str, show: bool) -> ProgressBar {
    let template = format!("{{bar:40}} {{pos}}/{{len}} {what}, {{elapsed}} elapsed, {{eta}} to go");
    bar(total, &template, show)
}
