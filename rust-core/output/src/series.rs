//! The `.vtp.series` file: the JSON index with which ParaView plays numbered files as one time
//! series,
//!
//! ```json
//! {
//!   "file-series-version": "1.0",
//!   "files": [
//!     { "name": "fibers_0.vtp", "time": 0.0 },
//!     { "name": "fibers_1.vtp", "time": 1.0 }
//!   ]
//! }
//! ```
//!
//! with names relative to the series file. Written and read here without a JSON library: the
//! reader accepts any JSON document and takes the `name` and `time` of each entry of `files`.

use std::fs;
use std::io::{self, Write};
use std::path::Path;

/// One file of a series.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesEntry {
    /// File name relative to the series file.
    pub name: String,
    /// Time, s.
    pub time: f64,
}

/// Relative tolerance on times when an entry is replaced: a new entry at time t replaces the
/// entries at times >= t (1 - tolerance). It absorbs the round-off between a time summed from
/// time steps and the same time read back from a restart directory name.
pub const SERIES_TIME_TOLERANCE: f64 = 1e-12;

fn invalid(path: &Path, what: impl std::fmt::Display) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidData,
        format!("{}: {what}", path.display()),
    )
}

/// Reads a series file. A missing file is an empty series; a file that is not a series is an
/// error naming the file and what is wrong.
pub fn read_series(path: &Path) -> io::Result<Vec<SeriesEntry>> {
    let text = match fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io::Error::new(e.kind(), format!("{}: {e}", path.display()))),
    };
    let doc = json::parse(&text).map_err(|e| invalid(path, e))?;
    let files = doc
        .get("files")
        .ok_or_else(|| invalid(path, "no \"files\" entry: not a .series file"))?;
    let json::Value::Array(files) = files else {
        return Err(invalid(path, "\"files\" is not an array"));
    };
    files
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let name = match f.get("name") {
                Some(json::Value::String(s)) => s.clone(),
                _ => return Err(invalid(path, format!("files[{i}] has no string \"name\""))),
            };
            let time = match f.get("time") {
                Some(json::Value::Number(t)) => *t,
                _ => return Err(invalid(path, format!("files[{i}] has no number \"time\""))),
            };
            Ok(SeriesEntry { name, time })
        })
        .collect()
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out
}

/// Writes a series file (through a temporary file and a rename, so that a reader never sees a
/// half-written index). Times must be finite.
pub fn write_series(path: &Path, entries: &[SeriesEntry]) -> io::Result<()> {
    let mut text = String::from("{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n");
    for (i, e) in entries.iter().enumerate() {
        if !e.time.is_finite() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{}: time {} of '{}' is not a finite number",
                    path.display(),
                    e.time,
                    e.name
                ),
            ));
        }
        let comma = if i + 1 < entries.len() { "," } else { "" };
        // `{:?}` is the shortest representation that reads back to the same f64, and valid JSON.
        text.push_str(&format!(
            "    {{ \"name\": \"{}\", \"time\": {:?} }}{comma}\n",
            escape(&e.name),
            e.time
        ));
    }
    text.push_str("  ]\n}\n");
    let tmp = path.with_extension("series.tmp");
    {
        let mut f = fs::File::create(&tmp)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", tmp.display())))?;
        f.write_all(text.as_bytes())?;
    }
    fs::rename(&tmp, path).map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))
}

/// Drops the entries at times >= `time` (within [`SERIES_TIME_TOLERANCE`]).
pub(crate) fn truncate_at(entries: &mut Vec<SeriesEntry>, time: f64) {
    let cut = time - SERIES_TIME_TOLERANCE * time.abs();
    entries.retain(|e| e.time < cut);
}

/// A minimal JSON reader (RFC 8259 values), enough for series files written by hand or by
/// other tools.
mod json {
    #[derive(Clone, Debug, PartialEq)]
    pub enum Value {
        Null,
        Bool(bool),
        Number(f64),
        String(String),
        Array(Vec<Value>),
        Object(Vec<(String, Value)>),
    }

    impl Value {
        pub fn get(&self, key: &str) -> Option<&Value> {
            match self {
                Value::Object(m) => m.iter().find(|(k, _)| k == key).map(|(_, v)| v),
                _ => None,
            }
        }
    }

    pub fn parse(text: &str) -> Result<Value, String> {
        let mut p = Parser {
            s: text.as_bytes(),
            i: 0,
        };
        let v = p.value(0)?;
        p.ws();
        if p.i != p.s.len() {
            return Err(p.err("trailing characters after the JSON document"));
        }
        Ok(v)
    }

    struct Parser<'a> {
        s: &'a [u8],
        i: usize,
    }

    impl Parser<'_> {
        fn err(&self, what: &str) -> String {
            let line = 1 + self.s[..self.i.min(self.s.len())]
                .iter()
                .filter(|&&c| c == b'\n')
                .count();
            format!("invalid JSON at line {line}: {what}")
        }

        fn ws(&mut self) {
            while self.i < self.s.len() && matches!(self.s[self.i], b' ' | b'\t' | b'\n' | b'\r') {
                self.i += 1;
            }
        }

        fn eat(&mut self, c: u8) -> bool {
            self.ws();
            if self.s.get(self.i) == Some(&c) {
                self.i += 1;
                true
            } else {
                false
            }
        }

        fn value(&mut self, depth: usize) -> Result<Value, String> {
            if depth > 64 {
                return Err(self.err("nested too deeply"));
            }
            self.ws();
            match self.s.get(self.i) {
                None => Err(self.err("unexpected end")),
                Some(b'{') => {
                    self.i += 1;
                    let mut m = Vec::new();
                    if self.eat(b'}') {
                        return Ok(Value::Object(m));
                    }
                    loop {
                        self.ws();
                        let k = self.string()?;
                        if !self.eat(b':') {
                            return Err(self.err("expected ':'"));
                        }
                        let v = self.value(depth + 1)?;
                        m.push((k, v));
                        if self.eat(b',') {
                            continue;
                        }
                        if self.eat(b'}') {
                            return Ok(Value::Object(m));
                        }
                        return Err(self.err("expected ',' or '}'"));
                    }
                }
                Some(b'[') => {
                    self.i += 1;
                    let mut a = Vec::new();
                    if self.eat(b']') {
                        return Ok(Value::Array(a));
                    }
                    loop {
                        a.push(self.value(depth + 1)?);
                        if self.eat(b',') {
                            continue;
                        }
                        if self.eat(b']') {
                            return Ok(Value::Array(a));
                        }
                        return Err(self.err("expected ',' or ']'"));
                    }
                }
                Some(b'"') => Ok(Value::String(self.string()?)),
                Some(_) => {
                    for (word, v) in [
                        ("true", Value::Bool(true)),
                        ("false", Value::Bool(false)),
                        ("null", Value::Null),
                    ] {
                        if self.s[self.i..].starts_with(word.as_bytes()) {
                            self.i += word.len();
                            return Ok(v);
                        }
                    }
                    let start = self.i;
                    while self.i < self.s.len()
                        && matches!(
                            self.s[self.i],
                            b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E'
                        )
                    {
                        self.i += 1;
                    }
                    let t = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
                    match t.parse::<f64>() {
                        Ok(x) if x.is_finite() && !t.is_empty() => Ok(Value::Number(x)),
                        _ => {
                            self.i = start;
                            Err(self.err("expected a value"))
                        }
                    }
                }
            }
        }

        fn string(&mut self) -> Result<String, String> {
            if self.s.get(self.i) != Some(&b'"') {
                return Err(self.err("expected a string"));
            }
            self.i += 1;
            let mut out = Vec::new();
            loop {
                match self.s.get(self.i) {
                    None => return Err(self.err("unterminated string")),
                    Some(b'"') => {
                        self.i += 1;
                        return String::from_utf8(out).map_err(|_| self.err("invalid UTF-8"));
                    }
                    Some(b'\\') => {
                        let c = *self
                            .s
                            .get(self.i + 1)
                            .ok_or_else(|| self.err("bad escape"))?;
                        self.i += 2;
                        let ch = match c {
                            b'"' => '"',
                            b'\\' => '\\',
                            b'/' => '/',
                            b'b' => '\u{8}',
                            b'f' => '\u{c}',
                            b'n' => '\n',
                            b'r' => '\r',
                            b't' => '\t',
                            b'u' => {
                                let hex = self
                                    .s
                                    .get(self.i..self.i + 4)
                                    .and_then(|h| std::str::from_utf8(h).ok())
                                    .and_then(|h| u32::from_str_radix(h, 16).ok())
                                    .ok_or_else(|| self.err("bad \\u escape"))?;
                                self.i += 4;
                                char::from_u32(hex).unwrap_or('\u{fffd}')
                            }
                            _ => return Err(self.err("bad escape")),
                        };
                        let mut buf = [0u8; 4];
                        out.extend_from_slice(ch.encode_utf8(&mut buf).as_bytes());
                    }
                    Some(&c) => {
                        out.push(c);
                        self.i += 1;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_what_it_writes() {
        let dir = std::env::temp_dir().join(format!("fiberfoam-series-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.vtp.series");
        let entries = vec![
            SeriesEntry {
                name: "a_0.vtp".into(),
                time: 0.0,
            },
            SeriesEntry {
                name: "a \"quoted\"\\_1.vtp".into(),
                time: 0.1 + 0.2,
            },
            SeriesEntry {
                name: "a_2.vtp".into(),
                time: 1e-300,
            },
        ];
        write_series(&path, &entries).unwrap();
        assert_eq!(read_series(&path).unwrap(), entries);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn reads_other_layouts_and_rejects_non_series() {
        let doc = r#"{"files":[{"time":2.5e0,"name":"x_3.vtp","extra":[1,{"a":null}]}],
                      "file-series-version":"1.0"}"#;
        let v = json::parse(doc).unwrap();
        assert_eq!(
            v.get("files"),
            Some(&json::Value::Array(vec![json::Value::Object(vec![
                ("time".into(), json::Value::Number(2.5)),
                ("name".into(), json::Value::String("x_3.vtp".into())),
                (
                    "extra".into(),
                    json::Value::Array(vec![
                        json::Value::Number(1.0),
                        json::Value::Object(vec![("a".into(), json::Value::Null)])
                    ])
                ),
            ])]))
        );
        assert!(json::parse("{\"files\": [}").is_err());
        assert!(json::parse("{} x").is_err());
        assert!(json::parse("{\"a\": nan}").is_err());
    }

    #[test]
    fn missing_file_is_empty_and_garbage_is_an_error_naming_the_file() {
        let dir = std::env::temp_dir().join(format!("fiberfoam-series-g-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("b.vtp.series");
        assert_eq!(read_series(&path).unwrap(), vec![]);
        fs::write(&path, "not json").unwrap();
        let e = read_series(&path).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidData);
        assert!(e.to_string().contains("b.vtp.series"), "{e}");
        fs::write(&path, "{\"files\": [{\"name\": \"b_0.vtp\"}]}").unwrap();
        let e = read_series(&path).unwrap_err();
        assert!(e.to_string().contains("files[0]"), "{e}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn truncation_uses_a_relative_tolerance() {
        let e = |t: f64| SeriesEntry {
            name: format!("{t}"),
            time: t,
        };
        let mut v = vec![e(0.0), e(0.09999999999999999), e(0.2), e(0.3)];
        truncate_at(&mut v, 0.1);
        assert_eq!(v, vec![e(0.0)]);
        let mut v = vec![e(0.0), e(1e-10), e(2e-10)];
        truncate_at(&mut v, 2e-10);
        assert_eq!(v, vec![e(0.0), e(1e-10)]);
        let mut v = vec![e(0.0)];
        truncate_at(&mut v, 0.0);
        assert_eq!(v, vec![]);
    }
}
