//! Writing values into a setup document without disturbing the user's comments and order.

use toml_edit::{Array, DocumentMut, Item, Table, TableLike};

use super::fields::{Field, Value};
use super::model::Setup;

/// Sets (or, for `Value::Absent`, removes) a key, keeping the comment that followed the old value.
pub fn write_value(doc: &mut DocumentMut, field: &Field, value: &Value) {
    let mut table: &mut dyn TableLike = doc.as_table_mut();
    for segment in field.section().split('.').filter(|s| !s.is_empty()) {
        let item = table.entry(segment).or_insert(Item::Table(Table::new()));
        if item.as_table_like().is_none() {
            *item = Item::Table(Table::new());
        }
        let Some(next) = item.as_table_like_mut() else {
            return;
        };
        table = next;
    }
    let name = field.name();
    let old = table.get(name).and_then(Item::as_value);
    let Some(mut new) = to_toml(value, old) else {
        table.remove(name);
        return;
    };
    if let Some(old) = old {
        *new.decor_mut() = old.decor().clone();
    }
    match table.get_mut(name) {
        Some(item) => *item = Item::Value(new),
        None => {
            table.insert(name, Item::Value(new));
        }
    }
}

/// Writes every field whose value differs from what the document holds.
pub fn write_setup(doc: &mut DocumentMut, before: &Setup, after: &Setup) {
    for f in super::fields::fields() {
        let value = f.value(after);
        if value != f.value(before) {
            write_value(doc, f, &value);
        }
    }
}

/// A TOML value for a field value; integers stay integers where the file used them.
fn to_toml(value: &Value, old: Option<&toml_edit::Value>) -> Option<toml_edit::Value> {
    let was_integer =
        |v: Option<&toml_edit::Value>| matches!(v, Some(toml_edit::Value::Integer(_)));
    let number = |x: f64, keep_integer: bool| -> toml_edit::Value {
        if keep_integer && x.fract() == 0.0 && x.abs() < 1e15 {
            toml_edit::Value::from(x as i64)
        } else {
            toml_edit::Value::from(x)
        }
    };
    match value {
        Value::Real(x) => Some(number(*x, was_integer(old))),
        Value::Text(t) => Some(toml_edit::Value::from(t.as_str())),
        Value::List(items) => {
            let ints = was_integer(old.and_then(|o| o.as_array()).and_then(|a| a.get(0)));
            let mut array: Array = items.iter().map(|x| number(*x, ints)).collect();
            if let Some(old) = old.and_then(|o| o.as_array()) {
                array.set_trailing(old.trailing().clone());
                array.set_trailing_comma(old.trailing_comma());
            }
            array.fmt();
            Some(toml_edit::Value::Array(array))
        }
        Value::Absent => None,
    }
}
