//! Scenario text edited by key: a value set at a dotted key (`vehicle.mass_kg`, an array's item
//! as `parachutes[0].diameter_m`), the text written again, so that the edited scenario is
//! validated exactly as a file would be (its ranges from the parameter table, its errors naming
//! the key). The Python package's `Scenario.with_values` and the command line's `target` read
//! and write scenarios this way.

use std::fmt;

/// A key that leads nowhere in the text (or text that is not TOML), with what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EditError {
    /// The key asked for.
    pub key: String,
    /// What is wrong, in English (e.g. `parachutes has 2 items (indices 0 to 1)`).
    pub message: String,
}

impl fmt::Display for EditError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

impl std::error::Error for EditError {}

fn error(key: &str, message: impl Into<String>) -> EditError {
    EditError {
        key: key.to_string(),
        message: message.into(),
    }
}

/// `text` (TOML) with each `(key, value)` of `values` set, written again.
pub fn with_values(text: &str, values: &[(String, toml::Value)]) -> Result<String, EditError> {
    let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        error("", format!("the scenario is not TOML: {}", e.message()))
    })?;
    for (key, value) in values {
        set_key(&mut table, key, value.clone())?;
    }
    toml::to_string(&table).map_err(|e| error("", e.to_string()))
}

/// The number at `key` in `text`, if the text gives one there (an integer read as a float).
pub fn number_at(text: &str, key: &str) -> Option<f64> {
    let table: toml::Table = text.parse().ok()?;
    let mut here = &toml::Value::Table(table);
    for part in key.split('.') {
        let (name, index) = split_index(part)?;
        here = here.as_table()?.get(name)?;
        if let Some(i) = index {
            here = here.as_array()?.get(i)?;
        }
    }
    match here {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Sets `key` in `table` to `value`; the error says which part of the key leads nowhere.
fn set_key(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), EditError> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(error(
            key,
            "not a key (write it as section.name, e.g. vehicle.mass_kg)",
        ));
    }
    let mut here = table;
    for (n, part) in parts.iter().enumerate() {
        let last = n + 1 == parts.len();
        let (name, index) = split_index(part)
            .ok_or_else(|| error(key, format!("{part:?} is not a name or name[index]")))?;
        match index {
            None if last => {
                here.insert(name.to_string(), value);
                return Ok(());
            }
            None => {
                let entry = here
                    .entry(name.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                here = entry
                    .as_table_mut()
                    .ok_or_else(|| error(key, format!("{name} is a value, not a section")))?;
            }
            Some(i) => {
                let items = here
                    .get_mut(name)
                    .and_then(toml::Value::as_array_mut)
                    .ok_or_else(|| error(key, format!("the scenario has no list {name}")))?;
                let len = items.len();
                let item = items.get_mut(i).ok_or_else(|| {
                    error(
                        key,
                        format!(
                            "{name} has {len} items (indices 0 to {})",
                            len.saturating_sub(1)
                        ),
                    )
                })?;
                if last {
                    *item = value;
                    return Ok(());
                }
                here = item
                    .as_table_mut()
                    .ok_or_else(|| error(key, format!("{name}[{i}] is a value, not a section")))?;
            }
        }
    }
    Ok(())
}

/// `name` or `name[i]`.
fn split_index(part: &str) -> Option<(&str, Option<usize>)> {
    match part.split_once('[') {
        None => Some((part, None)),
        Some((name, rest)) => {
            let i = rest.strip_suffix(']')?.parse().ok()?;
            Some((name, Some(i)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name = \"x\"\n[vehicle]\nmass_kg = 10.0\n[[parachutes]]\ndiameter_m = 5\n";

    #[test]
    fn a_value_is_set_at_its_key_and_read_back() {
        let t = with_values(
            TEXT,
            &[("vehicle.mass_kg".into(), toml::Value::Float(12.5))],
        )
        .unwrap();
        assert_eq!(number_at(&t, "vehicle.mass_kg"), Some(12.5));
        let t = with_values(
            &t,
            &[("parachutes[0].diameter_m".into(), toml::Value::Float(7.0))],
        )
        .unwrap();
        assert_eq!(number_at(&t, "parachutes[0].diameter_m"), Some(7.0));
        assert_eq!(number_at(TEXT, "parachutes[0].diameter_m"), Some(5.0));
        assert_eq!(number_at(TEXT, "vehicle.lift_to_drag"), None);
    }

    #[test]
    fn a_key_that_leads_nowhere_says_why() {
        let e = with_values(
            TEXT,
            &[("parachutes[3].diameter_m".into(), toml::Value::Float(1.0))],
        )
        .unwrap_err();
        assert_eq!(e.message, "parachutes has 1 items (indices 0 to 0)");
        let e = with_values(TEXT, &[("name.first".into(), toml::Value::Float(1.0))]).unwrap_err();
        assert_eq!(e.to_string(), "name.first: name is a value, not a section");
        assert!(with_values(TEXT, &[("a..b".into(), toml::Value::Float(1.0))]).is_err());
    }
}
