//! The writers against a real cloud: files read back with vtkio, series order on restart, CSV.

use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, FiberSpec, Vec3};
use fiberfoam_output::{
    read_series, write_vtk, write_vtk_labelled, CsvWriter, CSV_CONTACT_COLUMNS, CSV_HEADER,
};
use std::fs;
use std::path::PathBuf;
use vtkio::model::{Attribute, DataSet, IOBuffer, Piece, PolyDataPiece, VertexNumbers, Vtk};

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("output-{name}"));
    let _ = fs::remove_dir_all(&dir);
    dir
}

/// Two straight fibres: 10 segments along x at the origin, 4 segments along y at (0, 1e-3, 0).
fn two_fibres(params: CloudParams) -> Cloud {
    let mut cloud = Cloud::new(params).unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(10, 1.4e-3, 7.8e-6))
        .unwrap();
    let mut b = FiberSpec::straight(4, 0.5e-3, 7.8e-6);
    b.centre = Vec3::new(0.0, 1e-3, 0.0);
    b.direction = Vec3::y();
    cloud.add_fiber(&b).unwrap();
    cloud
}

fn read_piece(path: &std::path::Path) -> PolyDataPiece {
    let vtk = Vtk::import(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    match vtk.data {
        DataSet::PolyData { mut pieces, .. } => {
            assert_eq!(pieces.len(), 1);
            match pieces.remove(0) {
                Piece::Inline(p) => *p,
                _ => panic!("expected an inline piece"),
            }
        }
        other => panic!("expected PolyData, got {other:?}"),
    }
}

fn f64s(buf: &IOBuffer) -> Vec<f64> {
    match buf {
        IOBuffer::F64(v) => v.clone(),
        IOBuffer::I64(v) => v.iter().map(|&x| x as f64).collect(),
        other => panic!("unexpected buffer type {other:?}"),
    }
}

fn field<'a>(attrs: &'a [Attribute], name: &str) -> &'a IOBuffer {
    for a in attrs {
        if let Attribute::DataArray(d) = a {
            if d.name == name {
                return &d.data;
            }
        }
    }
    panic!("no field '{name}'");
}

/// (connectivity, offsets) of the polylines.
fn lines(piece: &PolyDataPiece) -> (Vec<u64>, Vec<u64>) {
    match piece.lines.clone().expect("no lines") {
        VertexNumbers::XML {
            connectivity,
            offsets,
        } => (connectivity, offsets),
        legacy => {
            let (c, o) = legacy.into_xml();
            (c, o)
        }
    }
}

#[test]
fn vtp_has_one_polyline_per_active_fibre_through_its_ends_and_joints() {
    let dir = scratch("polylines");
    let cloud = two_fibres(CloudParams::default());
    let path = write_vtk(&cloud, &dir.join("new/sub"), "fibers", 0.0).unwrap();
    assert_eq!(path, dir.join("new/sub/fibers_0.vtp"));
    let piece = read_piece(&path);
    assert_eq!(piece.num_points(), 11 + 5);
    let (conn, offsets) = lines(&piece);
    assert_eq!(offsets, vec![11, 16]);
    assert_eq!(conn, (0..16).collect::<Vec<u64>>());
    let pts = f64s(&piece.points);
    // Fibre 0: straight along x, centred at the origin, joints every L/10.
    for k in 0..=10 {
        let x = -0.7e-3 + k as f64 * 1.4e-4;
        assert!((pts[3 * k] - x).abs() < 1e-15, "point {k}: {}", pts[3 * k]);
        assert!(pts[3 * k + 1].abs() < 1e-15 && pts[3 * k + 2].abs() < 1e-15);
    }
    // Fibre 1: along y around y = 1e-3.
    for k in 0..=4 {
        let p = 3 * (11 + k);
        let y = 1e-3 - 0.25e-3 + k as f64 * 0.125e-3;
        assert!(pts[p].abs() < 1e-15 && (pts[p + 1] - y).abs() < 1e-15);
    }
    let fiber = f64s(field(&piece.data.point, "fiber"));
    assert_eq!(fiber[..11], [0.0; 11]);
    assert_eq!(fiber[11..], [1.0; 5]);
    let arc = f64s(field(&piece.data.point, "arc_length"));
    assert!((arc[10] - 1.4e-3).abs() < 1e-15 && (arc[15] - 0.5e-3).abs() < 1e-15);
    assert_eq!(f64s(field(&piece.data.point, "velocity")).len(), 3 * 16);
    for name in ["bend_angle", "twist_angle", "diameter", "radius", "point"] {
        assert_eq!(f64s(field(&piece.data.point, name)).len(), 16, "{name}");
    }
    let r = f64s(field(&piece.data.point, "radius"));
    assert!(r.iter().all(|&r| r == 0.5 * 7.8e-6), "{r:?}");
    assert_eq!(f64s(field(&piece.data.cell, "fiber")), vec![0.0, 1.0]);
    assert_eq!(f64s(field(&piece.data.cell, "segments")), vec![10.0, 4.0]);
    let dist = f64s(field(&piece.data.cell, "end_to_end_distance"));
    assert!((dist[0] - 1.4e-3).abs() < 1e-15 && (dist[1] - 0.5e-3).abs() < 1e-15);
    let err = f64s(field(&piece.data.cell, "length_error"));
    assert!(err.iter().all(|e| e.abs() < 1e-12), "{err:?}");
}

#[test]
fn point_velocity_is_the_flow_velocity_for_an_overdamped_fibre_in_uniform_flow() {
    let dir = scratch("velocity");
    let mut params = CloudParams::default();
    params.physics.inertia = false;
    let mut cloud = two_fibres(params);
    let u = Vec3::new(1e-3, -2e-3, 0.5e-3);
    cloud
        .step(1e-3, &AnalyticFlow::Uniform { velocity: u })
        .unwrap();
    let piece = read_piece(&write_vtk(&cloud, &dir, "f", cloud.time()).unwrap());
    let v = f64s(field(&piece.data.point, "velocity"));
    for p in 0..16 {
        for i in 0..3 {
            assert!(
                (v[3 * p + i] - u[i]).abs() < 1e-9 * u.norm(),
                "point {p} component {i}: {} vs {}",
                v[3 * p + i],
                u[i]
            );
        }
    }
    // The end points moved with the flow.
    let pts = f64s(&piece.points);
    assert!((pts[0] - (-0.7e-3 + u.x * 1e-3)).abs() < 1e-12);
}

#[test]
fn inactive_fibres_are_left_out_and_an_empty_cloud_gives_a_readable_file() {
    let dir = scratch("inactive");
    let mut cloud = two_fibres(CloudParams::default());
    cloud.deactivate(0).unwrap();
    let piece = read_piece(&write_vtk(&cloud, &dir, "f", 0.0).unwrap());
    assert_eq!(piece.num_points(), 5);
    assert_eq!(lines(&piece).1, vec![5]);
    assert_eq!(f64s(field(&piece.data.cell, "fiber")), vec![1.0]);
    cloud.deactivate(1).unwrap();
    let piece = read_piece(&write_vtk(&cloud, &dir, "f", 1.0).unwrap());
    assert_eq!(piece.num_points(), 0);
    assert_eq!(lines(&piece).1, Vec::<u64>::new());
}

#[test]
fn series_keeps_time_order_and_a_restart_replaces_the_later_entries() {
    let dir = scratch("series");
    let cloud = two_fibres(CloudParams::default());
    for t in [0.0, 0.5, 1.0, 1.5] {
        write_vtk(&cloud, &dir, "fibers", t).unwrap();
    }
    let series = dir.join("fibers.vtp.series");
    let names_times = |v: Vec<fiberfoam_output::SeriesEntry>| {
        v.into_iter().map(|e| (e.name, e.time)).collect::<Vec<_>>()
    };
    assert_eq!(
        names_times(read_series(&series).unwrap()),
        vec![
            ("fibers_0.vtp".to_string(), 0.0),
            ("fibers_1.vtp".to_string(), 0.5),
            ("fibers_2.vtp".to_string(), 1.0),
            ("fibers_3.vtp".to_string(), 1.5),
        ]
    );
    // Restart from t = 1.0 (as read back from a time directory: not bit-equal to the summed
    // time): the entries at 1.0 and 1.5 go, the new 1.0 takes index 2.
    let restart = 0.1 + 0.9000000000000001;
    assert_ne!(restart, 1.0);
    let p = write_vtk(&cloud, &dir, "fibers", restart).unwrap();
    assert_eq!(p.file_name().unwrap(), "fibers_2.vtp");
    write_vtk(&cloud, &dir, "fibers", 1.25).unwrap();
    assert_eq!(
        names_times(read_series(&series).unwrap()),
        vec![
            ("fibers_0.vtp".to_string(), 0.0),
            ("fibers_1.vtp".to_string(), 0.5),
            ("fibers_2.vtp".to_string(), restart),
            ("fibers_3.vtp".to_string(), 1.25),
        ]
    );
    // A write at an earlier time than all entries starts the series again.
    write_vtk(&cloud, &dir, "fibers", 0.0).unwrap();
    assert_eq!(
        names_times(read_series(&series).unwrap()),
        vec![("fibers_0.vtp".to_string(), 0.0)]
    );
    // The series text is the format ParaView reads.
    let text = fs::read_to_string(&series).unwrap();
    assert!(text.contains("\"file-series-version\": \"1.0\""), "{text}");
    assert!(
        text.contains("{ \"name\": \"fibers_0.vtp\", \"time\": 0.0 }"),
        "{text}"
    );
    // No temporary files left behind.
    for e in fs::read_dir(&dir).unwrap() {
        let n = e.unwrap().file_name().into_string().unwrap();
        assert!(!n.ends_with(".tmp"), "left over: {n}");
    }
}

#[test]
fn a_corrupt_series_is_an_error_and_bad_arguments_are_rejected() {
    let dir = scratch("corrupt");
    fs::create_dir_all(&dir).unwrap();
    fs::write(dir.join("f.vtp.series"), "{\"files\": 3}").unwrap();
    let cloud = two_fibres(CloudParams::default());
    let e = write_vtk(&cloud, &dir, "f", 0.0).unwrap_err();
    assert!(e.to_string().contains("f.vtp.series"), "{e}");
    assert!(write_vtk(&cloud, &dir, "g", f64::NAN).is_err());
    assert!(write_vtk(&cloud, &dir, "a/b", 0.0).is_err());
    assert!(write_vtk(&cloud, &dir, "", 0.0).is_err());
}

#[test]
fn csv_has_the_header_one_row_per_fibre_and_time_and_round_trips_the_numbers() {
    let dir = scratch("csv");
    fs::create_dir_all(&dir).unwrap();
    let path = dir.join("fibers.csv");
    let mut cloud = two_fibres(CloudParams::default());
    cloud.record_stresslets(true);
    let flow = AnalyticFlow::Shear { shear_rate: 4.69 };
    let mut w = CsvWriter::create(&path).unwrap();
    assert_eq!(w.write(&cloud, 0.0).unwrap(), 2);
    for _ in 0..3 {
        cloud.step(0.01, &flow).unwrap();
        assert_eq!(w.write(&cloud, cloud.time()).unwrap(), 2);
    }
    assert_eq!(w.rows(), 8);
    let text = fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], CSV_HEADER);
    assert!(CSV_HEADER.starts_with(
        "time,fiber,end_to_end_x,end_to_end_y,end_to_end_z,end_to_end_distance,length_error,\
         max_bend_angle,max_twist_angle,substeps"
    ));
    assert_eq!(lines.len(), 1 + 8);
    // The last rows are the current diagnostics, bit for bit.
    for (f, line) in lines[7..].iter().enumerate() {
        let v: Vec<&str> = line.split(',').collect();
        assert_eq!(v.len(), CSV_HEADER.split(',').count());
        let d = cloud.diagnostics(f).unwrap();
        assert_eq!(v[0].parse::<f64>().unwrap(), cloud.time());
        assert_eq!(v[1], f.to_string());
        assert_eq!(v[2].parse::<f64>().unwrap(), d.end_to_end.x);
        assert_eq!(v[3].parse::<f64>().unwrap(), d.end_to_end.y);
        assert_eq!(v[6].parse::<f64>().unwrap(), d.length_error);
        assert_eq!(v[7].parse::<f64>().unwrap(), d.max_bend_angle);
        assert_eq!(v[8].parse::<f64>().unwrap(), d.max_twist_angle);
        assert_eq!(v[9].parse::<u32>().unwrap(), d.substeps);
        let rest: Vec<f64> = v[10..].iter().map(|x| x.parse().unwrap()).collect();
        let mut want = vec![
            d.centre.x,
            d.centre.y,
            d.centre.z,
            d.max_tension,
            d.max_bending_moment,
            d.elastoviscous_number,
        ];
        want.extend_from_slice(&d.stresslet);
        assert!(d.stresslet.iter().any(|s| *s != 0.0));
        assert_eq!(rest, want);
    }
    drop(w);
    // Restart at the second write time: the rows from then on go.
    let t1: f64 = lines[3].split(',').next().unwrap().parse().unwrap();
    let mut w = CsvWriter::resume(&path, t1).unwrap();
    assert_eq!(w.rows(), 2);
    w.write(&cloud, t1).unwrap();
    let text = fs::read_to_string(&path).unwrap();
    assert_eq!(text.lines().count(), 1 + 4);
    // Another file is not taken over.
    fs::write(dir.join("other.csv"), "a,b\n1,2\n").unwrap();
    assert!(CsvWriter::resume(&dir.join("other.csv"), 0.0).is_err());
    // A file with the contact columns goes on with them: rows before the restart kept (a
    // truncated one dropped), the new rows with the contact columns.
    let path = dir.join("contacts.csv");
    let mut w = CsvWriter::create_with_contacts(&path).unwrap();
    w.write(&cloud, 0.5).unwrap();
    w.write(&cloud, 1.0).unwrap();
    drop(w);
    let text = fs::read_to_string(&path).unwrap();
    let columns = CSV_HEADER.split(',').count() + CSV_CONTACT_COLUMNS.split(',').count();
    fs::write(&path, format!("{text}1.5,0,1")).unwrap();
    let mut w = CsvWriter::resume(&path, 1.0).unwrap();
    assert_eq!(w.rows(), cloud.fiber_count() as u64);
    w.write(&cloud, 1.0).unwrap();
    let text = fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], format!("{CSV_HEADER},{CSV_CONTACT_COLUMNS}"));
    assert_eq!(lines.len(), 1 + 2 * cloud.fiber_count());
    assert!(lines[1..].iter().all(|l| l.split(',').count() == columns));
}

/// Labelled polylines: `fiber` holds each fibre's label instead of its index, for the active
/// fibres only; the geometry is that of the unlabelled file; a label list of another length
/// than the fibre count is refused.
#[test]
fn labelled_polylines_carry_the_labels() {
    let dir = scratch("labelled");
    let mut cloud = two_fibres(CloudParams::default());
    let mut c = FiberSpec::straight(3, 0.3e-3, 7.8e-6);
    c.centre = Vec3::new(0.0, -1e-3, 0.0);
    cloud.add_fiber(&c).unwrap();
    cloud.deactivate(1).unwrap();
    let plain = read_piece(&write_vtk(&cloud, &dir, "plain", 0.0).unwrap());
    let labelled =
        read_piece(&write_vtk_labelled(&cloud, Some(&[7, 8, 42]), &dir, "labelled", 0.0).unwrap());
    assert_eq!(f64s(field(&plain.data.cell, "fiber")), vec![0.0, 2.0]);
    assert_eq!(f64s(field(&labelled.data.cell, "fiber")), vec![7.0, 42.0]);
    let points = f64s(field(&labelled.data.point, "fiber"));
    assert_eq!(points.len(), 11 + 4);
    assert!(points[..11].iter().all(|&f| f == 7.0));
    assert!(points[11..].iter().all(|&f| f == 42.0));
    assert_eq!(
        f64s(field(&plain.data.point, "arc_length")),
        f64s(field(&labelled.data.point, "arc_length"))
    );
    let e = write_vtk_labelled(&cloud, Some(&[1, 2]), &dir, "short", 0.0).unwrap_err();
    assert!(e.to_string().contains("labels"), "{e}");
}
