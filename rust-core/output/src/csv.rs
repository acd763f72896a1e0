//! `fibers.csv`: one row per active fibre per write time.

use crate::series::SERIES_TIME_TOLERANCE;
use fiberfoam_core::Cloud;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// The header line of `fibers.csv`. Units: time s, end-to-end vector and distance m, angles
/// rad, length error dimensionless (joint gaps / fibre length), sub-steps of the fibre's last
/// step, centre of mass m, largest tension N (signed: negative is the largest compression),
/// largest bending moment N m, elastoviscous number dimensionless, the stresslet N m in
/// OpenFOAM's symmTensor order (the symmetric first moment of the fluid's forces about the
/// centre in the last sub-step; zero unless the cloud records it,
/// `fiberfoam_core::Cloud::record_stresslets`) (see `fiberfoam_core::FiberDiagnostics`).
pub const CSV_HEADER: &str = "time,fiber,end_to_end_x,end_to_end_y,end_to_end_z,\
end_to_end_distance,length_error,max_bend_angle,max_twist_angle,substeps,centre_x,centre_y,\
centre_z,max_tension,max_bending_moment,elastoviscous_number,stresslet_xx,stresslet_xy,\
stresslet_xz,stresslet_yy,stresslet_yz,stresslet_zz";

/// The columns added after [`CSV_HEADER`] when contacts are on
/// ([`CsvWriter::create_with_contacts`]): the segment pairs touching the fibre (gap below
/// `fiberfoam_core::contacts::TOUCHING_GAP` diameters, overlaps included), and its smallest gap
/// to any segment within one diameter, m (`inf` when none is that close; negative: overlap).
pub const CSV_CONTACT_COLUMNS: &str = "contacts,min_gap";

/// Writes `fibers.csv`. Every [`CsvWriter::write`] ends with a flush, so the file holds whole
/// rows for every write time so far, also when the run fails later.
///
/// Numbers are written with Rust's shortest round-trip formatting (`{:e}`, and `{:?}` for the
/// time), so reading them back gives the same f64 bits.
pub struct CsvWriter {
    out: BufWriter<File>,
    path: PathBuf,
    rows: u64,
    /// The contact columns are written.
    contacts: bool,
}

fn named(path: &Path, e: io::Error) -> io::Error {
    io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

impl CsvWriter {
    /// Creates (or truncates) the file and writes the header.
    pub fn create(path: &Path) -> io::Result<CsvWriter> {
        let file = File::create(path).map_err(|e| named(path, e))?;
        let mut w = CsvWriter {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            rows: 0,
            contacts: false,
        };
        writeln!(w.out, "{CSV_HEADER}").map_err(|e| named(path, e))?;
        w.out.flush().map_err(|e| named(path, e))?;
        Ok(w)
    }

    /// Creates (or truncates) the file with the contact columns ([`CSV_CONTACT_COLUMNS`])
    /// after the others, which are as [`CsvWriter::create`] writes them.
    pub fn create_with_contacts(path: &Path) -> io::Result<CsvWriter> {
        let file = File::create(path).map_err(|e| named(path, e))?;
        let mut w = CsvWriter {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            rows: 0,
            contacts: true,
        };
        writeln!(w.out, "{CSV_HEADER},{CSV_CONTACT_COLUMNS}").map_err(|e| named(path, e))?;
        w.out.flush().map_err(|e| named(path, e))?;
        Ok(w)
    }

    /// Continues an existing file for a run restarted at `time`: the rows at times >= `time`
    /// (within [`crate::SERIES_TIME_TOLERANCE`]) are dropped, the others kept. A file with the
    /// contact columns ([`CsvWriter::create_with_contacts`]) goes on with them. A missing file
    /// is created (without them); a file with another header is an error naming it.
    pub fn resume(path: &Path, time: f64) -> io::Result<CsvWriter> {
        let text = match fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == io::ErrorKind::NotFound => return CsvWriter::create(path),
            Err(e) => return Err(named(path, e)),
        };
        let mut lines = text.lines();
        let with_contacts = format!("{CSV_HEADER},{CSV_CONTACT_COLUMNS}");
        let header = lines.next();
        let contacts = header == Some(with_contacts.as_str());
        if header != Some(CSV_HEADER) && !contacts {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "{}: not a fibre CSV file (its first line is neither '{CSV_HEADER}' nor \
                     that with ',{CSV_CONTACT_COLUMNS}')",
                    path.display()
                ),
            ));
        }
        let header = header.expect("a header");
        let columns = header.split(',').count();
        let cut = time - SERIES_TIME_TOLERANCE * time.abs();
        let mut kept = String::from(header);
        kept.push('\n');
        let mut rows = 0;
        for line in lines {
            let t = line.split(',').next().and_then(|t| t.parse::<f64>().ok());
            // A truncated last line (a run killed mid-write) parses as a time too; keep whole
            // rows only.
            if matches!(t, Some(t) if t < cut) && line.split(',').count() == columns {
                kept.push_str(line);
                kept.push('\n');
                rows += 1;
            }
        }
        let tmp = path.with_extension("csv.tmp");
        fs::write(&tmp, kept).map_err(|e| named(&tmp, e))?;
        fs::rename(&tmp, path).map_err(|e| named(path, e))?;
        let file = OpenOptions::new()
            .append(true)
            .open(path)
            .map_err(|e| named(path, e))?;
        Ok(CsvWriter {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            rows,
            contacts,
        })
    }

    /// Appends one row per active fibre at `time` (s) and flushes; returns the rows written.
    pub fn write(&mut self, cloud: &Cloud, time: f64) -> io::Result<usize> {
        let mut n = 0;
        let census = if self.contacts {
            Some(
                cloud
                    .contact_census()
                    .map_err(|e| io::Error::other(e.to_string()))?,
            )
        } else {
            None
        };
        for (k, f) in cloud.active_fibers().enumerate() {
            let d = cloud
                .diagnostics(f)
                .map_err(|e| io::Error::other(e.to_string()))?;
            let e = d.end_to_end;
            write!(
                self.out,
                "{time:?},{f},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e},{:e},{:e},{:e},{:e}",
                e.x,
                e.y,
                e.z,
                e.norm(),
                d.length_error,
                d.max_bend_angle,
                d.max_twist_angle,
                d.substeps,
                d.centre.x,
                d.centre.y,
                d.centre.z,
                d.max_tension,
                d.max_bending_moment,
                d.elastoviscous_number
            )
            .map_err(|e| named(&self.path, e))?;
            for c in d.stresslet {
                write!(self.out, ",{c:e}").map_err(|e| named(&self.path, e))?;
            }
            if let Some(c) = &census {
                let c = &c.fibers[k];
                write!(self.out, ",{},{:e}", c.contacts, c.min_gap)
                    .map_err(|e| named(&self.path, e))?;
            }
            writeln!(self.out).map_err(|e| named(&self.path, e))?;
            n += 1;
        }
        self.out.flush().map_err(|e| named(&self.path, e))?;
        self.rows += n as u64;
        Ok(n)
    }

    /// Data rows in the file (without the header).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}
