//! Paths into a TOML document: finding, reaching and removing its values.

use toml::{Table, Value};

/// One step of a path into a TOML document.
#[derive(Debug, Clone)]
pub(super) enum Step {
    Key(String),
    Index(usize),
}

/// Every path to a value (leaves, arrays and tables) below `value`, parents first.
pub(super) fn paths(value: &Value, prefix: &mut Vec<Step>, found: &mut Vec<Vec<Step>>) {
    match value {
        Value::Table(table) => {
            for (key, child) in table {
                prefix.push(Step::Key(key.clone()));
                found.push(prefix.clone());
                paths(child, prefix, found);
                prefix.pop();
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                prefix.push(Step::Index(i));
                found.push(prefix.clone());
                paths(child, prefix, found);
                prefix.pop();
            }
        }
        _ => {}
    }
}

pub(super) fn at<'a>(root: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    let mut value = root;
    for step in path {
        value = match (step, value) {
            (Step::Key(key), Value::Table(table)) => table.get_mut(key)?,
            (Step::Index(i), Value::Array(items)) => items.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(value)
}

/// The last key along a path: the key whose range a number is drawn from.
pub(super) fn key_of(path: &[Step]) -> &str {
    path.iter()
        .rev()
        .find_map(|s| match s {
            Step::Key(k) => Some(k.as_str()),
            Step::Index(_) => None,
        })
        .unwrap_or("")
}

pub(super) fn remove(root: &mut Value, path: &[Step]) {
    let Some((last, parent)) = path.split_last() else {
        return;
    };
    match (last, at(root, parent)) {
        (Step::Key(key), Some(Value::Table(table))) => {
            table.remove(key);
        }
        (Step::Index(i), Some(Value::Array(items))) if *i < items.len() => {
            items.remove(*i);
        }
        _ => {}
    }
}

pub(super) fn table<'a>(root: &'a mut Value, name: &str) -> &'a mut Table {
    let Value::Table(top) = root else {
        unreachable!("a document is a table")
    };
    if name.is_empty() {
        return top;
    }
    let entry = top
        .entry(name.to_string())
        .or_insert_with(|| Value::Table(Table::new()));
    if !entry.is_table() {
        *entry = Value::Table(Table::new());
    }
    entry.as_table_mut().expect("a table")
}

pub(super) fn float(value: f64) -> Value {
    Value::Float(value)
}
