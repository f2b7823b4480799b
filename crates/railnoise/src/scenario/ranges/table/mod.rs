//! The table of every key: its domain and plausible range, in the unit it is written in, kept
//! by subject and joined into one slice at compile time.

use super::KeyRange;

mod modal_wheel;
mod noise;
mod run;
mod track;
mod wheel;

const PARTS: [&[KeyRange]; 5] = [
    run::KEYS,
    wheel::KEYS,
    track::KEYS,
    modal_wheel::KEYS,
    noise::KEYS,
];

const COUNT: usize = {
    let mut count = 0;
    let mut i = 0;
    while i < PARTS.len() {
        count += PARTS[i].len();
        i += 1;
    }
    count
};

/// Every physical key, its domain and plausible range (also in the README).
pub const RANGES: &[KeyRange] = &joined();

/// The parts one after another (stable Rust has no `concat` of `const` slices).
const fn joined() -> [KeyRange; COUNT] {
    let mut all = [PARTS[0][0]; COUNT];
    let (mut part, mut at) = (0, 0);
    while part < PARTS.len() {
        let mut i = 0;
        while i < PARTS[part].len() {
            all[at] = PARTS[part][i];
            at += 1;
            i += 1;
        }
        part += 1;
    }
    all
}
