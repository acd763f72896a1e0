//! VTK XML PolyData: one polyline per active fibre, and the series index.

use crate::geometry::fiber_points;
use crate::series::{read_series, truncate_at, write_series, SeriesEntry};
use fiberfoam_core::{Cloud, Error};
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use vtkio::model::{
    Attribute, Attributes, ByteOrder, DataSet, PolyDataPiece, Version, VertexNumbers, Vtk,
};

fn core_error(e: Error) -> io::Error {
    io::Error::other(e.to_string())
}

/// The active fibres of `cloud` as VTK PolyData: one polyline (cell) per active fibre, in fibre
/// order, through its N+1 points (first end, the joints, last end).
///
/// Point data: `fiber` (index in the cloud), `point` (0..=N along the fibre), `arc_length` (m),
/// `bend_angle` and `twist_angle` (rad, deviation from equilibrium at a joint, 0 at the ends),
/// `radius` (m, for ParaView's Tube filter, "By Absolute Scalar"), `diameter` (m), `velocity`
/// (m/s, rigid-body velocity of the segments at the point), `bending_moment` (N m, 0 at the
/// ends).
///
/// Cell data: `fiber`, `segments`, `length_error` (joint gaps / fibre length),
/// `max_bend_angle`, `max_twist_angle` (rad), `end_to_end_distance` (m), `substeps` (of the last
/// step), `centre` (m, centre of mass), `max_bending_moment` (N m).
///
/// The polylines hold what the fibres' shape gives; the tension and the elastoviscous number,
/// which come from the last step's solve and flow, are in the time series (and, in OpenFOAM,
/// the lagrangian cloud): a polyline file is the same whether written from the stepping cloud
/// or from a cloud rebuilt from the segment states (as a decomposed run's master does).
pub fn fiber_polydata(cloud: &Cloud) -> Result<Vtk, Error> {
    fiber_polydata_labelled(cloud, None)
}

/// As [`fiber_polydata`], with `fiber` (point and cell data) the label `labels[f]` of fibre
/// `f` instead of its index: a host that holds its fibres in another order than its own
/// numbering (a cloud rebuilt from the fibres alive, fibres added in freed places) writes its
/// own numbers. `labels` must have one entry per fibre ever added.
pub fn fiber_polydata_labelled(cloud: &Cloud, labels: Option<&[usize]>) -> Result<Vtk, Error> {
    if let Some(l) = labels {
        if l.len() != cloud.fiber_count() {
            return Err(Error::BufferLength {
                name: "labels",
                expected: cloud.fiber_count(),
                got: l.len(),
            });
        }
    }
    let label = |f: usize| labels.map_or(f, |l| l[f]) as i64;
    let mut points = Vec::new();
    let mut connectivity = Vec::new();
    let mut offsets = Vec::new();
    let mut p_fiber = Vec::new();
    let mut p_index = Vec::new();
    let mut p_arc = Vec::new();
    let mut p_bend = Vec::new();
    let mut p_twist = Vec::new();
    let mut p_diameter = Vec::new();
    let mut p_velocity = Vec::new();
    let mut p_moment = Vec::new();
    let mut c_centre = Vec::new();
    let mut c_moment = Vec::new();
    let mut c_fiber = Vec::new();
    let mut c_segments = Vec::new();
    let mut c_length_error = Vec::new();
    let mut c_bend = Vec::new();
    let mut c_twist = Vec::new();
    let mut c_distance = Vec::new();
    let mut c_substeps = Vec::new();
    for f in cloud.active_fibers() {
        let fp = fiber_points(cloud, f)?;
        let d = cloud.diagnostics(f)?;
        for (k, x) in fp.positions.iter().enumerate() {
            connectivity.push((points.len() / 3) as u64);
            points.extend_from_slice(x.as_slice());
            p_fiber.push(label(f));
            p_index.push(k as i64);
        }
        offsets.push(connectivity.len() as u64);
        p_arc.extend_from_slice(&fp.arc_length);
        p_bend.extend_from_slice(&fp.bend_angle);
        p_twist.extend_from_slice(&fp.twist_angle);
        p_diameter.extend_from_slice(&fp.diameter);
        p_moment.extend_from_slice(&fp.bending_moment);
        for v in &fp.velocities {
            p_velocity.extend_from_slice(v.as_slice());
        }
        c_fiber.push(label(f));
        c_segments.push(fp.positions.len().saturating_sub(1) as i64);
        c_length_error.push(d.length_error);
        c_bend.push(d.max_bend_angle);
        c_twist.push(d.max_twist_angle);
        c_distance.push(d.end_to_end.norm());
        c_substeps.push(i64::from(d.substeps));
        c_centre.extend_from_slice(d.centre.as_slice());
        c_moment.push(d.max_bending_moment);
    }
    let data = Attributes {
        point: vec![
            Attribute::scalars("fiber", 1).with_data(p_fiber),
            Attribute::scalars("point", 1).with_data(p_index),
            Attribute::scalars("arc_length", 1).with_data(p_arc),
            Attribute::scalars("bend_angle", 1).with_data(p_bend),
            Attribute::scalars("twist_angle", 1).with_data(p_twist),
            Attribute::scalars("radius", 1)
                .with_data(p_diameter.iter().map(|d| 0.5 * d).collect::<Vec<f64>>()),
            Attribute::scalars("diameter", 1).with_data(p_diameter),
            Attribute::vectors("velocity").with_data(p_velocity),
            Attribute::scalars("bending_moment", 1).with_data(p_moment),
        ],
        cell: vec![
            Attribute::scalars("fiber", 1).with_data(c_fiber),
            Attribute::scalars("segments", 1).with_data(c_segments),
            Attribute::scalars("length_error", 1).with_data(c_length_error),
            Attribute::scalars("max_bend_angle", 1).with_data(c_bend),
            Attribute::scalars("max_twist_angle", 1).with_data(c_twist),
            Attribute::scalars("end_to_end_distance", 1).with_data(c_distance),
            Attribute::scalars("substeps", 1).with_data(c_substeps),
            Attribute::vectors("centre").with_data(c_centre),
            Attribute::scalars("max_bending_moment", 1).with_data(c_moment),
        ],
    };
    Ok(Vtk {
        version: Version::new_xml(1, 0),
        byte_order: ByteOrder::LittleEndian,
        title: String::from("fiberfoam fibres"),
        file_path: None,
        data: DataSet::inline(PolyDataPiece {
            points: points.into(),
            lines: Some(VertexNumbers::XML {
                connectivity,
                offsets,
            }),
            data,
            ..Default::default()
        }),
    })
}

/// Writes the active fibres of `cloud` at `time` (s) to `<directory>/<name>_<index>.vtp` and
/// updates `<directory>/<name>.vtp.series`; returns the path of the `.vtp` file.
///
/// The series is kept on disk: the existing file is read, its entries at times >= `time` are
/// dropped (a restart from an earlier time replaces what followed it; see
/// [`crate::SERIES_TIME_TOLERANCE`]), the new entry is appended and the file is rewritten.
/// `<index>` is the number of entries kept before this one (skipping any name that a kept entry
/// uses), so a run numbers its files 0, 1, 2, ... and a restarted run continues the numbering.
/// `directory` is created if missing. The `.vtp` is complete on disk before the series names it.
pub fn write_vtk(cloud: &Cloud, directory: &Path, name: &str, time: f64) -> io::Result<PathBuf> {
    write_vtk_labelled(cloud, None, directory, name, time)
}

/// As [`write_vtk`], the fibres labelled as [`fiber_polydata_labelled`] says.
pub fn write_vtk_labelled(
    cloud: &Cloud,
    labels: Option<&[usize]>,
    directory: &Path,
    name: &str,
    time: f64,
) -> io::Result<PathBuf> {
    if !time.is_finite() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("VTK write time {time} is not a finite number"),
        ));
    }
    if name.is_empty() || name.contains(['/', '\\']) {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("VTK file name '{name}' must be non-empty and contain no path separator"),
        ));
    }
    fs::create_dir_all(directory)
        .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", directory.display())))?;
    let series_path = directory.join(format!("{name}.vtp.series"));
    let mut entries = read_series(&series_path)?;
    truncate_at(&mut entries, time);
    let mut index = entries.len();
    let file_name = loop {
        let candidate = format!("{name}_{index}.vtp");
        if entries.iter().all(|e| e.name != candidate) {
            break candidate;
        }
        index += 1;
    };
    let path = directory.join(&file_name);
    let vtk = fiber_polydata_labelled(cloud, labels).map_err(core_error)?;
    let tmp = directory.join(format!(".{file_name}.tmp"));
    {
        let file = fs::File::create(&tmp)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", tmp.display())))?;
        let mut w = BufWriter::new(file);
        vtk.write_xml(&mut w)
            .map_err(|e| io::Error::other(format!("{}: {e}", path.display())))?;
        w.write_all(b"\n")?;
        w.flush()?;
    }
    fs::rename(&tmp, &path)
        .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
    entries.push(SeriesEntry {
        name: file_name,
        time,
    });
    write_series(&series_path, &entries)?;
    Ok(path)
}
