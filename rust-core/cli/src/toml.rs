//! A reader for the subset of TOML that scenes use.
//!
//! Supported: comments (`#` to the end of the line), `[table]` and `[[array_of_tables]]`
//! headers with bare names, and `key = value` lines with bare keys, where a value is a float
//! (`1.0`, `1e-3`, `2E9`, `-0.5`), an integer (`10`, `1_000`), a string (`"basic"` with the
//! escapes `\" \\ \n \t`, or `'literal'`), a boolean, or an array of values (which may span
//! lines, nest, and end with a comma). `nan` and `inf` are rejected. Dotted keys, inline tables
//! and dates are not part of the subset and are errors. Every error names the line.

use std::fmt;

/// A value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Float(f64),
    Integer(i64),
    String(String),
    Bool(bool),
    Array(Vec<Value>),
}

impl Value {
    /// What kind of value this is, for error messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Float(_) => "a float",
            Value::Integer(_) => "an integer",
            Value::String(_) => "a string",
            Value::Bool(_) => "a boolean",
            Value::Array(_) => "an array",
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Float(x) => write!(f, "{x:?}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::String(s) => write!(f, "{s:?}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Array(a) => {
                write!(f, "[")?;
                for (i, v) in a.iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{v}")?;
                }
                write!(f, "]")
            }
        }
    }
}

/// `key = value` with the line it is on (1-based).
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub key: String,
    pub value: Value,
    pub line: usize,
}

/// A table: the root (name ""), a `[name]` table or one `[[name]]` element.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub name: String,
    /// True for an element of an array of tables.
    pub is_array_element: bool,
    /// Line of the header (0 for the root table).
    pub line: usize,
    pub entries: Vec<Entry>,
}

impl Table {
    pub fn get(&self, key: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.key == key)
    }
}

/// A parsed document: the root table first, then the tables in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    pub tables: Vec<Table>,
}

impl Document {
    /// The `[name]` table, if present.
    pub fn table(&self, name: &str) -> Option<&Table> {
        self.tables
            .iter()
            .find(|t| t.name == name && !t.is_array_element)
    }

    /// The elements of the `[[name]]` array, in order.
    pub fn array<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Table> {
        self.tables
            .iter()
            .filter(move |t| t.name == name && t.is_array_element)
    }
}

/// A syntax error.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    pub line: usize,
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

fn err<T>(line: usize, message: impl Into<String>) -> Result<T, ParseError> {
    Err(ParseError {
        line,
        message: message.into(),
    })
}

fn is_bare(name: &str) -> bool {
    !name.is_empty()
        && name
            .bytes()
            .all(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'-')
}

/// Removes a comment, respecting strings. Returns the code part.
fn strip_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut escaped = false;
    for (i, c) in line.char_indices() {
        match quote {
            Some('"') if escaped => escaped = false,
            Some('"') if c == '\\' => escaped = true,
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '"' || c == '\'' => quote = Some(c),
            None if c == '#' => return &line[..i],
            None => {}
        }
    }
    line
}

/// Bracket depth change of a code fragment, ignoring brackets in strings.
fn bracket_balance(code: &str) -> i64 {
    let mut depth = 0;
    let mut quote: Option<char> = None;
    let mut escaped = false;
    for c in code.chars() {
        match quote {
            Some('"') if escaped => escaped = false,
            Some('"') if c == '\\' => escaped = true,
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None => match c {
                '"' | '\'' => quote = Some(c),
                '[' => depth += 1,
                ']' => depth -= 1,
                _ => {}
            },
        }
    }
    depth
}

/// Parses a document.
pub fn parse(text: &str) -> Result<Document, ParseError> {
    let mut tables = vec![Table {
        name: String::new(),
        is_array_element: false,
        line: 0,
        entries: Vec::new(),
    }];
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let lineno = i + 1;
        let code = strip_comment(lines[i]).trim();
        i += 1;
        if code.is_empty() {
            continue;
        }
        if let Some(rest) = code.strip_prefix("[[") {
            let Some(name) = rest.strip_suffix("]]") else {
                return err(
                    lineno,
                    format!("'{code}': a table array header is [[name]]"),
                );
            };
            let name = name.trim();
            if !is_bare(name) {
                return err(
                    lineno,
                    format!("'{name}' is not a table name (letters, digits, '_' and '-' only)"),
                );
            }
            if tables.iter().any(|t| t.name == name && !t.is_array_element) {
                return err(lineno, format!("[[{name}]] after [{name}]: use one form"));
            }
            tables.push(Table {
                name: name.to_string(),
                is_array_element: true,
                line: lineno,
                entries: Vec::new(),
            });
            continue;
        }
        if let Some(rest) = code.strip_prefix('[') {
            let Some(name) = rest.strip_suffix(']') else {
                return err(lineno, format!("'{code}': a table header is [name]"));
            };
            let name = name.trim();
            if !is_bare(name) {
                return err(
                    lineno,
                    format!(
                        "'{name}' is not a table name (letters, digits, '_' and '-' only; \
                         dotted names are not supported)"
                    ),
                );
            }
            if let Some(t) = tables.iter().find(|t| t.name == name) {
                return err(
                    lineno,
                    format!("table [{name}] is already defined at line {}", t.line),
                );
            }
            tables.push(Table {
                name: name.to_string(),
                is_array_element: false,
                line: lineno,
                entries: Vec::new(),
            });
            continue;
        }
        let Some((key, value)) = code.split_once('=') else {
            return err(
                lineno,
                format!("'{code}': expected 'key = value', '[table]' or '[[table]]'"),
            );
        };
        let key = key.trim();
        if !is_bare(key) {
            return err(
                lineno,
                format!(
                    "'{key}' is not a key (letters, digits, '_' and '-' only; dotted and \
                     quoted keys are not supported)"
                ),
            );
        }
        // An array may continue on the following lines until its brackets close.
        let mut value_text = value.trim().to_string();
        let mut depth = bracket_balance(&value_text);
        while depth > 0 && i < lines.len() {
            let more = strip_comment(lines[i]);
            i += 1;
            value_text.push(' ');
            value_text.push_str(more.trim());
            depth = bracket_balance(&value_text);
        }
        if depth > 0 {
            return err(
                lineno,
                format!("key '{key}': the array is not closed with ']'"),
            );
        }
        let table = tables.last_mut().expect("the root table is always there");
        let full_key = if table.name.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", table.name)
        };
        let value = parse_value(&value_text).map_err(|m| ParseError {
            line: lineno,
            message: format!("key '{full_key}': {m}"),
        })?;
        if let Some(prev) = table.get(key) {
            return err(
                lineno,
                format!(
                    "key '{full_key}' is already set at line {} in this table",
                    prev.line
                ),
            );
        }
        table.entries.push(Entry {
            key: key.to_string(),
            value,
            line: lineno,
        });
    }
    Ok(Document { tables })
}

/// Parses one complete value.
pub fn parse_value(text: &str) -> Result<Value, String> {
    let mut p = ValueParser {
        s: text.trim(),
        i: 0,
    };
    if p.s.is_empty() {
        return Err("no value after '='".into());
    }
    let v = p.value(0)?;
    p.ws();
    if p.i != p.s.len() {
        return Err(format!(
            "unexpected '{}' after the value (one value per line)",
            &p.s[p.i..]
        ));
    }
    Ok(v)
}

struct ValueParser<'a> {
    s: &'a str,
    i: usize,
}

impl ValueParser<'_> {
    fn ws(&mut self) {
        while let Some(c) = self.s[self.i..].chars().next() {
            if c.is_whitespace() {
                self.i += c.len_utf8();
            } else {
                break;
            }
        }
    }

    fn peek(&self) -> Option<char> {
        self.s[self.i..].chars().next()
    }

    fn value(&mut self, depth: usize) -> Result<Value, String> {
        if depth > 8 {
            return Err("arrays nested too deeply".into());
        }
        self.ws();
        match self.peek() {
            None => Err("missing value".into()),
            Some('[') => {
                self.i += 1;
                let mut items = Vec::new();
                loop {
                    self.ws();
                    if self.peek() == Some(']') {
                        self.i += 1;
                        return Ok(Value::Array(items));
                    }
                    items.push(self.value(depth + 1)?);
                    self.ws();
                    match self.peek() {
                        Some(',') => self.i += 1,
                        Some(']') => {}
                        Some(c) => {
                            return Err(format!("expected ',' or ']' in an array, got '{c}'"))
                        }
                        None => return Err("the array is not closed with ']'".into()),
                    }
                }
            }
            Some('{') => Err("inline tables are not supported: use a [table]".into()),
            Some('"') => self.basic_string(),
            Some('\'') => {
                let rest = &self.s[self.i + 1..];
                let end = rest.find('\'').ok_or("the string is not closed with '")?;
                let out = rest[..end].to_string();
                self.i += end + 2;
                Ok(Value::String(out))
            }
            Some(_) => {
                let start = self.i;
                while let Some(c) = self.peek() {
                    if c.is_whitespace() || c == ',' || c == ']' {
                        break;
                    }
                    self.i += c.len_utf8();
                }
                scalar(&self.s[start..self.i])
            }
        }
    }

    fn basic_string(&mut self) -> Result<Value, String> {
        self.i += 1;
        let mut out = String::new();
        let mut chars = self.s[self.i..].char_indices();
        while let Some((k, c)) = chars.next() {
            match c {
                '"' => {
                    self.i += k + 1;
                    return Ok(Value::String(out));
                }
                '\\' => match chars.next() {
                    Some((_, '"')) => out.push('"'),
                    Some((_, '\\')) => out.push('\\'),
                    Some((_, 'n')) => out.push('\n'),
                    Some((_, 't')) => out.push('\t'),
                    Some((_, e)) => return Err(format!("unsupported escape '\\{e}' in a string")),
                    None => break,
                },
                c => out.push(c),
            }
        }
        Err("the string is not closed with \"".into())
    }
}

/// A boolean or a number.
fn scalar(t: &str) -> Result<Value, String> {
    match t {
        "true" => return Ok(Value::Bool(true)),
        "false" => return Ok(Value::Bool(false)),
        _ => {}
    }
    let lower = t.to_ascii_lowercase();
    let unsigned = lower.trim_start_matches(['+', '-']);
    if unsigned == "nan" || unsigned == "inf" || unsigned == "infinity" {
        return Err(format!("{t} is not allowed: values must be finite numbers"));
    }
    let ok_chars = t
        .bytes()
        .all(|c| c.is_ascii_digit() || matches!(c, b'+' | b'-' | b'.' | b'e' | b'E' | b'_'));
    if !ok_chars || !t.bytes().any(|c| c.is_ascii_digit()) {
        return Err(format!(
            "'{t}' is not a value (a number, a \"string\", true/false or an [array])"
        ));
    }
    if t.contains("__") || t.starts_with('_') || t.ends_with('_') {
        return Err(format!("'{t}': '_' only between digits"));
    }
    let clean: String = t.chars().filter(|&c| c != '_').collect();
    let is_float = clean.contains(['.', 'e', 'E']);
    if !is_float {
        return clean
            .parse::<i64>()
            .map(Value::Integer)
            .map_err(|_| format!("'{t}' is not an integer in the 64-bit range"));
    }
    if clean.starts_with('.')
        || clean.ends_with('.')
        || clean.contains(".e")
        || clean.contains(".E")
    {
        return Err(format!("'{t}': a decimal point needs digits on both sides"));
    }
    match clean.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(Value::Float(x)),
        Ok(_) => Err(format!("{t} is out of the range of a 64-bit float")),
        Err(_) => Err(format!("'{t}' is not a number")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(text: &str) -> Value {
        parse_value(text).unwrap_or_else(|e| panic!("{text}: {e}"))
    }

    #[test]
    fn numbers() {
        assert_eq!(one("1.0"), Value::Float(1.0));
        assert_eq!(one("1e-3"), Value::Float(1e-3));
        assert_eq!(one("2e9"), Value::Float(2e9));
        assert_eq!(one("2E9"), Value::Float(2e9));
        assert_eq!(one("-0.5"), Value::Float(-0.5));
        assert_eq!(one("+7.8e-6"), Value::Float(7.8e-6));
        assert_eq!(one("10"), Value::Integer(10));
        assert_eq!(one("-3"), Value::Integer(-3));
        assert_eq!(one("1_000"), Value::Integer(1000));
        assert_eq!(one("1.4e-3"), Value::Float(1.4e-3));
        for bad in [
            "1.", ".5", "1.e3", "1__0", "_1", "1e", "--1", "0x10", "1.2.3",
        ] {
            assert!(parse_value(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn nan_and_inf_are_rejected() {
        for bad in ["nan", "NaN", "-nan", "inf", "+inf", "-inf", "1e999"] {
            let e = parse_value(bad).unwrap_err();
            assert!(e.contains("finite") || e.contains("range"), "{bad}: {e}");
        }
        let e = parse_value("[0.0, nan, 1.0]").unwrap_err();
        assert!(e.contains("nan"), "{e}");
    }

    #[test]
    fn strings_booleans_arrays() {
        assert_eq!(one("\"shear\""), Value::String("shear".into()));
        assert_eq!(
            one("\"a \\\"b\\\" # c\""),
            Value::String("a \"b\" # c".into())
        );
        assert_eq!(one("'C:\\x'"), Value::String("C:\\x".into()));
        assert_eq!(one("true"), Value::Bool(true));
        assert_eq!(one("false"), Value::Bool(false));
        assert_eq!(
            one("[1, 2.5, -3e-1,]"),
            Value::Array(vec![
                Value::Integer(1),
                Value::Float(2.5),
                Value::Float(-0.3)
            ])
        );
        assert_eq!(
            one("[[0.0, 0.1], [0.2, 0.3]]"),
            Value::Array(vec![
                Value::Array(vec![Value::Float(0.0), Value::Float(0.1)]),
                Value::Array(vec![Value::Float(0.2), Value::Float(0.3)]),
            ])
        );
        assert_eq!(one("[]"), Value::Array(vec![]));
        for bad in ["[1 2]", "[1,", "\"open", "{a = 1}", "1 2", "yes", "True"] {
            assert!(parse_value(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn document_structure_comments_and_multiline_arrays() {
        let doc = parse(
            "# a scene\n\
             top = 1\n\
             [fluid]   # the fluid\n\
             viscosity = 1.0 # Pa s\n\
             name = \"x # not a comment\"\n\
             \n\
             [[fiber]]\n\
             joint_angles = [\n\
               [0.0, 0.1], # first\n\
               [0.0, 0.2],\n\
             ]\n\
             [[fiber]]\n\
             segments = 3\n",
        )
        .unwrap();
        assert_eq!(doc.tables.len(), 4);
        assert_eq!(doc.tables[0].get("top").unwrap().value, Value::Integer(1));
        let fluid = doc.table("fluid").unwrap();
        assert_eq!(fluid.line, 3);
        assert_eq!(fluid.get("viscosity").unwrap().line, 4);
        assert_eq!(
            fluid.get("name").unwrap().value,
            Value::String("x # not a comment".into())
        );
        let fibers: Vec<&Table> = doc.array("fiber").collect();
        assert_eq!(fibers.len(), 2);
        let ja = fibers[0].get("joint_angles").unwrap();
        assert_eq!(ja.line, 8);
        assert_eq!(ja.value.to_string(), "[[0.0, 0.1], [0.0, 0.2]]");
        assert_eq!(fibers[1].line, 12);
        assert_eq!(fibers[1].get("segments").unwrap().value, Value::Integer(3));
        assert!(doc.table("fiber").is_none());
    }

    #[test]
    fn syntax_errors_name_the_line() {
        let cases = [
            (
                "[a]\nx = 1\nx = 2\n",
                3,
                "key 'a.x' is already set at line 2",
            ),
            ("[a]\n[a]\n", 2, "already defined at line 1"),
            ("[a.b]\n", 1, "dotted"),
            ("a.b = 1\n", 1, "dotted"),
            ("\n\nx = \n", 3, "no value"),
            ("x = [1,\n2,\n", 1, "not closed"),
            ("x 1\n", 1, "expected 'key = value'"),
            ("[fiber]\n[[fiber]]\n", 2, "use one form"),
            ("\n\nd = nan\n", 3, "key 'd': nan"),
            ("[[x]\n", 1, "[[name]]"),
        ];
        for (text, line, what) in cases {
            let e = parse(text).unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.message.contains(what), "{text:?}: {e}");
        }
    }
}
