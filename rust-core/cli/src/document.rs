//! The scene document: TOML 1.0 parsed by the `toml` crate into a tree that keeps the byte span
//! of every key and value, so that every error can name its line.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;
use std::ops::Range;
use toml::Spanned;

/// A value of the document.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Float(f64),
    Integer(i64),
    String(String),
    Bool(bool),
    /// A TOML date or time (no scene key takes one), as written.
    Datetime(String),
    Array(Vec<Node>),
    Table(Table),
}

/// A value with its byte span in the document.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    pub value: Value,
    pub span: Range<usize>,
}

/// `key = value`, with the span of the value (which starts on the key's line; a table's span
/// starts at its header).
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub key: String,
    pub key_span: Range<usize>,
    pub value: Node,
}

/// A table's entries in the order of the document's keys (sorted by their position).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Table {
    pub entries: Vec<Entry>,
}

impl Table {
    pub fn get(&self, key: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.key == key)
    }
}

impl Value {
    /// What kind of value this is, for error messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Float(_) => "a float",
            Value::Integer(_) => "an integer",
            Value::String(_) => "a string",
            Value::Bool(_) => "a boolean",
            Value::Datetime(_) => "a date",
            Value::Array(_) => "an array",
            Value::Table(_) => "a table",
        }
    }
}

/// Longest value text quoted in an error: a 10 MB array is not printed back whole.
const MAX_SHOWN: usize = 120;

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut s = String::new();
        write_value(&mut s, self);
        if s.len() > MAX_SHOWN {
            let mut cut = MAX_SHOWN;
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            s.truncate(cut);
            s.push_str(" ...");
        }
        f.write_str(&s)
    }
}

fn write_value(s: &mut String, v: &Value) {
    use std::fmt::Write as _;
    if s.len() > MAX_SHOWN {
        return;
    }
    match v {
        Value::Float(x) => {
            let _ = write!(s, "{x:?}");
        }
        Value::Integer(i) => {
            let _ = write!(s, "{i}");
        }
        Value::String(t) => {
            let _ = write!(s, "{t:?}");
        }
        Value::Bool(b) => {
            let _ = write!(s, "{b}");
        }
        Value::Datetime(d) => s.push_str(d),
        Value::Array(a) => {
            s.push('[');
            for (i, n) in a.iter().enumerate() {
                if i > 0 {
                    s.push_str(", ");
                }
                write_value(s, &n.value);
                if s.len() > MAX_SHOWN {
                    return;
                }
            }
            s.push(']');
        }
        Value::Table(t) => {
            s.push('{');
            for (i, e) in t.entries.iter().enumerate() {
                if i > 0 {
                    s.push_str(", ");
                }
                let _ = write!(s, "{} = ", e.key);
                write_value(s, &e.value.value);
                if s.len() > MAX_SHOWN {
                    return;
                }
            }
            s.push('}');
        }
    }
}

/// A parse error: the 1-based line and the `toml` crate's message.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    pub line: Option<usize>,
    pub message: String,
}

/// Maps byte offsets to 1-based lines in O(log n).
pub struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    pub fn new(text: &str) -> Lines {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Lines { starts }
    }

    pub fn line(&self, offset: usize) -> usize {
        self.starts.partition_point(|&s| s <= offset)
    }
}

/// The crate's message on one line, followed by the text it points at (a bare "duplicate
/// key" does not say which).
fn with_snippet(text: &str, span: Option<Range<usize>>, message: &str) -> String {
    let mut m = message
        .trim()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ");
    if let Some(span) = span {
        let line_end = text[span.start.min(text.len())..]
            .find(['\n', '\r'])
            .map_or(text.len(), |i| span.start + i);
        let end = span.end.clamp(span.start, line_end);
        let snippet = text.get(span.start..end).unwrap_or("").trim();
        if !snippet.is_empty() {
            let shown: String = snippet.chars().take(60).collect();
            m.push_str(&format!(" (at `{shown}`)"));
        }
    }
    m
}

/// The key under which the `toml` crate hands a date to serde.
const DATETIME_FIELD: &str = "$__toml_private_datetime";

/// Parses a document into its root table.
pub fn parse(text: &str, lines: &Lines) -> Result<Table, ParseError> {
    let root: Spanned<Raw> = toml::from_str(text).map_err(|e| ParseError {
        line: e.span().map(|s| lines.line(s.start)),
        message: with_snippet(text, e.span(), e.message()),
    })?;
    let span = root.span();
    match node(root.into_inner(), span).value {
        Value::Table(t) => Ok(t),
        _ => unreachable!("a TOML document is a table"),
    }
}

/// What serde hands over, before the spans are folded in.
enum Raw {
    Float(f64),
    Integer(i64),
    String(String),
    Bool(bool),
    Array(Vec<Spanned<Raw>>),
    Table(Vec<(String, Spanned<Raw>)>),
    Datetime(String),
}

fn node(raw: Raw, span: Range<usize>) -> Node {
    let value = match raw {
        Raw::Float(x) => Value::Float(x),
        Raw::Integer(i) => Value::Integer(i),
        Raw::String(s) => Value::String(s),
        Raw::Bool(b) => Value::Bool(b),
        Raw::Array(a) => Value::Array(
            a.into_iter()
                .map(|n| {
                    let s = n.span();
                    node(n.into_inner(), s)
                })
                .collect(),
        ),
        Raw::Datetime(d) => Value::Datetime(d),
        Raw::Table(mut entries) => {
            entries.sort_by_key(|(_, v)| v.span().start);
            Value::Table(Table {
                entries: entries
                    .into_iter()
                    .map(|(k, v)| {
                        let s = v.span();
                        Entry {
                            key: k,
                            key_span: s.clone(),
                            value: node(v.into_inner(), s),
                        }
                    })
                    .collect(),
            })
        }
    };
    Node { value, span }
}

impl<'de> Deserialize<'de> for Raw {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Raw, D::Error> {
        d.deserialize_any(RawVisitor)
    }
}

struct RawVisitor;

impl<'de> Visitor<'de> for RawVisitor {
    type Value = Raw;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a TOML value")
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Raw, E> {
        Ok(Raw::Bool(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Raw, E> {
        Ok(Raw::Integer(v))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Raw, E> {
        i64::try_from(v)
            .map(Raw::Integer)
            .map_err(|_| E::custom(format!("integer {v} is beyond the range of TOML")))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Raw, E> {
        Ok(Raw::Float(v))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Raw, E> {
        Ok(Raw::String(v.to_string()))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Raw, E> {
        Ok(Raw::String(v))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Raw, A::Error> {
        let mut items = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 16));
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        Ok(Raw::Array(items))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Raw, A::Error> {
        let mut entries = Vec::new();
        while let Some(key) = map.next_key::<String>()? {
            if key == DATETIME_FIELD {
                return Ok(Raw::Datetime(map.next_value::<String>()?));
            }
            let value = map.next_value::<Spanned<Raw>>()?;
            entries.push((key, value));
        }
        Ok(Raw::Table(entries))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(text: &str) -> Table {
        parse(text, &Lines::new(text)).unwrap()
    }

    #[test]
    fn keys_and_values_keep_their_lines() {
        let text = "[a]\nx = 1\n\n[[f]]\ny = [1.5, \"s\"]\n[[f]]\nz = true\n";
        let lines = Lines::new(text);
        let root = doc(text);
        let a = &root.get("a").unwrap();
        let Value::Table(t) = &a.value.value else {
            panic!()
        };
        assert_eq!(lines.line(t.get("x").unwrap().key_span.start), 2);
        let Value::Array(f) = &root.get("f").unwrap().value.value else {
            panic!()
        };
        assert_eq!(f.len(), 2);
        let Value::Table(t1) = &f[1].value else {
            panic!()
        };
        assert_eq!(lines.line(t1.get("z").unwrap().key_span.start), 7);
        assert_eq!(root.entries[0].key, "a");
    }

    #[test]
    fn toml_1_0_forms_are_read() {
        let root = doc(
            "a.b = 0x10\n\"q k\" = 0o7\nt = {x = 0b11}\ns = \"\"\"\nmulti\"\"\"\nd = 1979-05-27\n",
        );
        let Value::Table(a) = &root.get("a").unwrap().value.value else {
            panic!()
        };
        assert_eq!(a.get("b").unwrap().value.value, Value::Integer(16));
        assert_eq!(root.get("q k").unwrap().value.value, Value::Integer(7));
        assert_eq!(
            root.get("s").unwrap().value.value,
            Value::String("multi".into())
        );
        assert_eq!(
            root.get("d").unwrap().value.value,
            Value::Datetime("1979-05-27".into())
        );
    }

    #[test]
    fn toml_errors_have_a_line() {
        for (text, line) in [
            ("a = 1\nb = 01\n", 2),
            ("a = 1\n\nb = +.5\n", 3),
            ("a = 1_\n", 1),
            ("a = 1\na = 2\n", 2),
            ("[t]\nx = [1,\n", 2),
        ] {
            let e = parse(text, &Lines::new(text)).unwrap_err();
            assert_eq!(e.line, Some(line), "{text:?}: {e:?}");
            assert!(!e.message.is_empty());
        }
    }
}
