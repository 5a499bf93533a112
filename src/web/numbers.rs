//! Integers and floats in the page's document, as the model's schema reads them. JavaScript
//! writes 10.0 as 10, and 5001 may be a grid id (`u32`) or a stiffness (`f64`): the document's
//! numbers are walked by the schema's own `Deserialize` ([`ModelFile`]), and each number becomes
//! the kind the schema asks for there. A key the schema gains is typed with no list to keep.

use crate::model::schema::ModelFile;
use serde::Deserialize;
use serde::de::value::{Error, StringDeserializer};
use serde::de::{self, DeserializeSeed, IntoDeserializer, Visitor};
use std::cell::RefCell;
use toml::Value;

/// Where a value sits in the document: keys of tables and indices of arrays.
#[derive(Clone)]
enum Step {
    Key(String),
    Index(usize),
}

/// Makes each number in `document` an integer where the schema reads an integer and a float
/// where it reads a float. An untagged choice (`modes = [1, 2]` or `"all"`, `cg = [x, y, z]` or
/// `"centroid"`) reads its value without saying a type: a whole number there stays a float when
/// the schema still reads the document so, else it is an integer. A document the schema refuses
/// is typed up to the refusal; the model loader then reports it with its line.
pub fn type_by_schema(document: &mut Value) {
    floats(document);
    let untyped = RefCell::new(Vec::new());
    let _ = ModelFile::deserialize(Probe {
        value: document,
        path: Vec::new(),
        untyped: &untyped,
    });
    if !reads(document) {
        return;
    }
    for path in untyped.into_inner() {
        let Some(value) = at(document, &path) else {
            continue;
        };
        let Value::Integer(i) = *value else {
            continue;
        };
        *value = Value::Float(i as f64);
        if !reads(document)
            && let Some(value) = at(document, &path)
        {
            *value = Value::Integer(i);
        }
    }
}

/// The schema reads the document (its values, not yet the model's checks).
fn reads(document: &Value) -> bool {
    ModelFile::deserialize(document.clone()).is_ok()
}

fn at<'a>(document: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    path.iter().try_fold(document, |v, step| match (step, v) {
        (Step::Key(k), Value::Table(t)) => t.get_mut(k),
        (Step::Index(i), Value::Array(a)) => a.get_mut(*i),
        _ => None,
    })
}

/// Every integer as a float: the starting point before the schema asks for integers.
fn floats(value: &mut Value) {
    match value {
        Value::Integer(i) => *value = Value::Float(*i as f64),
        Value::Array(items) => items.iter_mut().for_each(floats),
        Value::Table(table) => table.iter_mut().for_each(|(_, v)| floats(v)),
        _ => {}
    }
}

/// The float's value as an integer, if it is a whole number an f64 holds exactly.
fn whole(x: f64) -> Option<i64> {
    (x.fract() == 0.0 && x.abs() < 9.0e15).then_some(x as i64)
}

fn to_integer(value: &mut Value) {
    if let Value::Float(x) = value
        && let Some(i) = whole(*x)
    {
        *value = Value::Integer(i);
    }
}

/// A deserializer over one value of the document that retypes the value as it is read, and
/// notes the whole numbers read without a type.
struct Probe<'a> {
    value: &'a mut Value,
    path: Vec<Step>,
    untyped: &'a RefCell<Vec<Vec<Step>>>,
}

macro_rules! integer {
    ($($name:ident)*) => {$(
        fn $name<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
            to_integer(self.value);
            self.deserialize_any(visitor)
        }
    )*};
}

impl<'de> de::Deserializer<'de> for Probe<'_> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.value {
            Value::String(s) => visitor.visit_str(s),
            Value::Integer(i) => visitor.visit_i64(*i),
            Value::Float(x) => match whole(*x) {
                // Read without a type (an untagged choice): offered as the integer it may be.
                Some(i) => {
                    *self.value = Value::Integer(i);
                    self.untyped.borrow_mut().push(self.path);
                    visitor.visit_i64(i)
                }
                None => visitor.visit_f64(*x),
            },
            Value::Boolean(b) => visitor.visit_bool(*b),
            Value::Datetime(d) => visitor.visit_string(d.to_string()),
            Value::Array(items) => visitor.visit_seq(Seq {
                items: items.iter_mut().enumerate(),
                path: self.path,
                untyped: self.untyped,
            }),
            Value::Table(table) => visitor.visit_map(Map {
                entries: table.iter_mut(),
                value: None,
                path: self.path,
                untyped: self.untyped,
            }),
        }
    }

    fn deserialize_f64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        if let Value::Integer(i) = self.value {
            *self.value = Value::Float(*i as f64);
        }
        match self.value {
            Value::Float(x) => visitor.visit_f64(*x),
            _ => self.deserialize_any(visitor),
        }
    }

    fn deserialize_f32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        self.deserialize_f64(visitor)
    }

    integer!(deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64 deserialize_u128
             deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64 deserialize_i128);

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        visitor.visit_some(self)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Error> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        match self.value {
            Value::String(s) => visitor.visit_enum(s.clone().into_deserializer()),
            _ => self.deserialize_any(visitor),
        }
    }

    serde::forward_to_deserialize_any! {
        bool char str string bytes byte_buf unit unit_struct seq tuple tuple_struct map struct
        identifier ignored_any
    }
}

/// The path of an array item or a table entry inside `path`.
fn below(path: &[Step], step: Step) -> Vec<Step> {
    let mut path = path.to_vec();
    path.push(step);
    path
}

struct Seq<'a> {
    items: std::iter::Enumerate<std::slice::IterMut<'a, Value>>,
    path: Vec<Step>,
    untyped: &'a RefCell<Vec<Vec<Step>>>,
}

impl<'de> de::SeqAccess<'de> for Seq<'_> {
    type Error = Error;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Error> {
        let Some((i, value)) = self.items.next() else {
            return Ok(None);
        };
        seed.deserialize(Probe {
            value,
            path: below(&self.path, Step::Index(i)),
            untyped: self.untyped,
        })
        .map(Some)
    }
}

struct Map<'a> {
    entries: toml::map::IterMut<'a, String, Value>,
    value: Option<(Vec<Step>, &'a mut Value)>,
    path: Vec<Step>,
    untyped: &'a RefCell<Vec<Vec<Step>>>,
}

impl<'de> de::MapAccess<'de> for Map<'_> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((key, value)) = self.entries.next() else {
            return Ok(None);
        };
        self.value = Some((below(&self.path, Step::Key(key.clone())), value));
        let key: StringDeserializer<Error> = key.clone().into_deserializer();
        seed.deserialize(key).map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
        match self.value.take() {
            Some((path, value)) => seed.deserialize(Probe {
                value,
                path,
                untyped: self.untyped,
            }),
            None => Err(de::Error::custom("a value without its key")),
        }
    }
}
