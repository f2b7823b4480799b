//! Naming the key behind a type error inside a tagged table.
//!
//! `[track]` and `[wheel]` are chosen by `model`, `[[defect]]` by `kind`: serde reads such a
//! table whole before it knows its type, so a wrong value inside it (`beam = 3`) is reported
//! at the table's header and without its key ("expected string or map"). When that happens the
//! table is read again key by key: the first key whose removal makes the error go away (or
//! turn into "missing field" for that key) is the one to blame.

use serde::de::DeserializeOwned;

use super::{DefectSpec, TrackSpec, WheelSpec};
use crate::error::Error;

/// The key a parse error of `text` is about, as an error naming table, key and value; `None`
/// when the text is not TOML or no tagged table is at fault (the parser's own message, with
/// its line, is then the better one).
pub(super) fn blamed_key(text: &str) -> Option<Error> {
    let document: toml::Table = toml::from_str(text).ok()?;
    let tables = [("track", "model"), ("wheel", "model")];
    for (name, tag) in tables {
        let Some(table) = document.get(name) else {
            continue;
        };
        let found = if name == "track" {
            culprit::<TrackSpec>(table, tag)
        } else {
            culprit::<WheelSpec>(table, tag)
        };
        if let Some(error) = found {
            return Some(error.within(format!("[{name}]")));
        }
    }
    let defects = document.get("defect")?.as_array()?;
    defects.iter().enumerate().find_map(|(index, defect)| {
        defect_culprit(defect).map(|e| e.within(format!("[[defect]] {}", index + 1)))
    })
}

/// A defect's culprit, looking inside its `[[defect.also]]` tables first.
fn defect_culprit(defect: &toml::Value) -> Option<Error> {
    let also = defect.get("also").and_then(toml::Value::as_array);
    for (index, inner) in also.into_iter().flatten().enumerate() {
        if let Some(error) = defect_culprit(inner) {
            return Some(error.within(format!("[[defect.also]] {}", index + 1)));
        }
    }
    culprit::<DefectSpec>(defect, "kind")
}

/// The key of `table` (other than its tag) without which it reads as a `T`.
fn culprit<T: DeserializeOwned>(table: &toml::Value, tag: &str) -> Option<Error> {
    let error = table.clone().try_into::<T>().err()?;
    let keys = table.as_table()?;
    keys.iter()
        .filter(|(key, _)| *key != tag && *key != "also")
        .find(|(key, _)| {
            let mut without = keys.clone();
            without.remove(*key);
            match toml::Value::Table(without).try_into::<T>() {
                Ok(_) => true,
                Err(e) => e.message().contains(&format!("missing field `{key}`")),
            }
        })
        .map(|(key, value)| {
            let reason = error
                .message()
                .lines()
                .next()
                .unwrap_or_default()
                .to_string();
            Error::Scenario(format!("{key} = {value}: {reason}"))
        })
}
