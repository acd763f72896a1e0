//! Report `two-way`: the mesh-independence plots of two-way coupling (`docs/two-way.md`), drawn
//! from the figures the OpenFOAM sweeps measured and printed, kept in `docs/data/`:
//! - `two-way-settling.csv` (`tools/sweep-two-way-settling.sh`): a settling rigid fibre's speed
//!   over its one-way speed against L/dx, with and without the self-interaction correction;
//! - `two-way-orbit.csv` (`tools/sweep-two-way-flip.sh`, `tools/sweep-two-way-period.sh`): a rigid
//!   fibre's flip time or orbit period in shear over Jeffery + Cox against L/dx, one-way, corrected
//!   and uncorrected.
//!
//! The sweeps take minutes to hours of OpenFOAM runs, so the report does not run them: it reads
//! their figures. A missing orbit file leaves that plot out.

use crate::svg::{Plot, Series, Style};
use std::path::Path;

/// One CSV of the sweeps: rows of optional numbers (an empty field is a figure not measured),
/// after a text first column where `text_first`.
struct Table {
    rows: Vec<(String, Vec<Option<f64>>)>,
}

fn parse(text: &str, expected: &str, text_first: bool) -> Result<Table, String> {
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let header = lines.next().ok_or("empty file")?.replace(' ', "");
    if header != expected {
        return Err(format!("header '{header}', expected '{expected}'"));
    }
    let columns = header.split(',').count();
    let mut rows = Vec::new();
    for (i, l) in lines.enumerate() {
        let f: Vec<&str> = l.split(',').map(str::trim).collect();
        if f.len() != columns {
            return Err(format!(
                "row {}: {} fields, expected {columns}",
                i + 1,
                f.len()
            ));
        }
        let first = if text_first { 1 } else { 0 };
        let numbers = f[first..]
            .iter()
            .map(|v| {
                if v.is_empty() {
                    Ok(None)
                } else {
                    v.parse::<f64>()
                        .map(Some)
                        .map_err(|_| format!("row {}: '{v}' is not a number", i + 1))
                }
            })
            .collect::<Result<Vec<_>, String>>()?;
        let name = if text_first {
            f[0].to_string()
        } else {
            String::new()
        };
        rows.push((name, numbers));
    }
    Ok(Table { rows })
}

const SETTLING_HEADER: &str = "cells_per_length,box_lengths,corrected,uncorrected";
const ORBIT_HEADER: &str = "measure,aspect,cells_per_length,one_way,corrected,uncorrected";

/// The figures read.
pub struct Data {
    settling: Table,
    orbit: Option<Table>,
}

/// Reads `docs/data/two-way-settling.csv` and, when present, `docs/data/two-way-orbit.csv`.
pub fn read(data: &Path) -> Result<Data, String> {
    let read = |name: &str| std::fs::read_to_string(data.join(name));
    let settling = read("two-way-settling.csv")
        .map_err(|e| format!("two-way-settling.csv: {e}"))
        .and_then(|t| {
            parse(&t, SETTLING_HEADER, false).map_err(|e| format!("two-way-settling.csv: {e}"))
        })?;
    let orbit = match read("two-way-orbit.csv") {
        Ok(t) => {
            Some(parse(&t, ORBIT_HEADER, true).map_err(|e| format!("two-way-orbit.csv: {e}"))?)
        }
        Err(_) => None,
    };
    Ok(Data { settling, orbit })
}

/// The points (x, column) of the rows that pass `keep`, x from column `x`.
fn points(
    t: &Table,
    keep: impl Fn(&(String, Vec<Option<f64>>)) -> bool,
    x: usize,
    column: usize,
) -> Vec<(f64, f64)> {
    t.rows
        .iter()
        .filter(|r| keep(r))
        .filter_map(|(_, v)| Some((v[x]?, v[column]?)))
        .collect()
}

/// Lines through measured points; a point alone as a marker.
fn drawn(p: &[(f64, f64)]) -> Style {
    if p.len() == 1 {
        Style::Markers
    } else {
        Style::LineMarkers
    }
}

/// The SVG plots.
pub fn render(d: &Data) -> Vec<(String, String)> {
    let mut files = Vec::new();

    // Settling: the numbers are L/dx, box, corrected, uncorrected
    let s = &d.settling;
    let mut plot = Plot::new(
        "Settling rigid fibre, two-way: speed / one-way speed vs L/dx",
        "L/dx (cells per fibre length)",
        "two-way speed / one-way speed",
        true,
        false,
    );
    let mut boxes: Vec<f64> = s.rows.iter().filter_map(|(_, v)| v[1]).collect();
    boxes.sort_by(f64::total_cmp);
    boxes.dedup();
    for b in boxes {
        for (column, what) in [(2, "corrected"), (3, "uncorrected")] {
            let p = points(s, |(_, v)| v[1] == Some(b), 0, column);
            if !p.is_empty() {
                let style = drawn(&p);
                plot.add(Series::new(&format!("{what}, box {b} L"), p, style));
            }
        }
    }
    plot.h_lines.push((1.0, "one-way".to_string()));
    files.push(("two-way-settling.svg".to_string(), plot.render()));

    // Orbit: measure (text), then aspect, L/dx, one-way, corrected, uncorrected
    if let Some(o) = &d.orbit {
        let mut plot = Plot::new(
            "Rigid fibre in shear, two-way: time / Jeffery + Cox vs L/dx",
            "L/dx (cells per fibre length)",
            "measured / Jeffery + Cox",
            true,
            false,
        );
        let mut kinds: Vec<(String, f64)> = o
            .rows
            .iter()
            .filter_map(|(m, v)| Some((m.clone(), v[0]?)))
            .collect();
        kinds.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        kinds.dedup();
        for (measure, aspect) in kinds {
            for (column, what) in [(2, "one-way"), (3, "corrected"), (4, "uncorrected")] {
                let p = points(o, |(m, v)| *m == measure && v[0] == Some(aspect), 1, column);
                if !p.is_empty() {
                    let style = drawn(&p);
                    plot.add(Series::new(
                        &format!("{measure} r {aspect}, {what}"),
                        p,
                        style,
                    ));
                }
            }
        }
        plot.h_lines.push((1.0, "Jeffery + Cox".to_string()));
        files.push(("two-way-orbit.svg".to_string(), plot.render()));
    }
    files
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_fields_are_figures_not_measured() {
        let t = parse(
            "# comment\ncells_per_length,box_lengths,corrected,uncorrected\n4,8,0.96,\n",
            SETTLING_HEADER,
            false,
        )
        .unwrap();
        assert_eq!(t.rows.len(), 1);
        assert_eq!(t.rows[0].1, vec![Some(4.0), Some(8.0), Some(0.96), None]);
        assert!(parse("a,b\n", SETTLING_HEADER, false).is_err());
        assert!(parse(
            "cells_per_length,box_lengths,corrected,uncorrected\n4,x,1,1\n",
            SETTLING_HEADER,
            false
        )
        .is_err());
    }

    #[test]
    fn the_committed_settling_figures_draw() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/data");
        let d = read(&root).unwrap();
        let files = render(&d);
        assert!(files[0].1.contains("<polyline"), "no line drawn");
    }
}
