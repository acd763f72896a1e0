//! fiberfoam-output: the result files of a fibre cloud.
//!
//! - [`write_vtk`]: one VTK XML PolyData file (`.vtp`) per write time, one polyline per active
//!   fibre through its end and joint points, plus a `.vtp.series` index that ParaView opens as
//!   one time series. The series lives on disk, so a restarted run continues it correctly.
//! - [`CsvWriter`]: `fibers.csv`, one row per active fibre per write time with the fibre's
//!   diagnostics, at full precision.
//!
//! Both writers leave valid files behind after every call, so a run that fails later keeps what
//! it wrote.

mod csv;
mod geometry;
mod series;
mod vtk;

pub use csv::{CsvWriter, CSV_CONTACT_COLUMNS, CSV_HEADER};
pub use geometry::{fiber_points, FiberPoints};
pub use series::{read_series, write_series, SeriesEntry, SERIES_TIME_TOLERANCE};
pub use vtk::{fiber_polydata, fiber_polydata_labelled, write_vtk, write_vtk_labelled};
