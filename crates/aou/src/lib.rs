//! # atb-aou: read ATB V.3 `.aou` output files
//!
//! ATB (Articulated Total Body) prints its input cards back at the head of
//! every `.aou` listing, then the run's output. This crate reads the whole
//! listing into typed, serde-serialisable structures that remember where each
//! value stood, so that a finding built on them can say "page 13, line 407".
//!
//! Principal types:
//! - [`AouFile`], returned by [`read`]: the model of one file.
//! - [`Header`] (banner and Cards A), [`Segment`] and [`Joint`] (Cards B),
//!   [`Vehicle`] (Cards C), [`Plane`] (Cards D), [`ForceFunction`] (Cards E,
//!   with [`ForceFunction::eval`] reproducing ATB's evaluation rules),
//!   [`PlaneContact`] and [`SegmentContact`] (Cards F).
//! - [`Span`]: 1-based line and printed page of a value.
//! - [`ReadError`]: why a file could not be read, with its place.
//!
//! One module per card group: [`cards::a`] … [`cards::g`], [`run`] for what
//! follows the echo, [`th`] for time-history pages.
//!
//! ```
//! let text = include_bytes!("../../../fixtures/minimal.aou");
//! let file = atb_aou::read(text)?;
//! assert_eq!(file.header.units.length, "IN.");
//! let f13 = file.function(13).expect("function 13");
//! assert_eq!(f13.eval(0.1), 5.0); // a tabulated point
//! assert_eq!(f13.eval(9.0), 4000.0); // held at the last ordinate
//! let c = &file.plane_contacts[0];
//! println!("plane {} vs segment {} at {}", c.plane, c.contact_segment, c.span);
//! # Ok::<(), atb_aou::ReadError>(())
//! ```

pub mod blocks;
pub mod cards;
mod cursor;
pub mod document;
pub mod error;
pub mod file;
pub mod fortran;
mod resolve;
pub mod run;
pub mod text;
pub mod th;

pub use atb_model as model;
pub use atb_model::Cards;
pub use atb_model::{
    bodies, frames, ArticulatedBody, Bodies, BodyKind, NotPrinted, VehicleSegments,
};
pub use blocks::{BlockKind, BlockRow, NamedBlock};
pub use cards::a::{Header, Units};
pub use cards::b::{Joint, Segment, SubjectCard};
pub use cards::c::{PulseRow, Vehicle, VehicleKind};
pub use cards::d::Plane;
pub use cards::e::{ForceFunction, FunctionKind, FunctionPart};
pub use cards::f::{slot_roles, PlaneContact, SegmentContact, SlotRole};
pub use cursor::Warning;
pub use document::{
    read, read_named, read_named_with_limit, read_with_limit, Companion, Diagnostics,
    UnparsedBlock, DEFAULT_MAX_INPUT,
};
pub use error::ReadError;
pub use file::AouFile;
pub use run::{ConvergenceFailure, CpuTime, InjuryResults, LabelledValue, PrintedHic};
pub use text::Span;
pub use th::{
    read_time_histories, ChannelPeak, Column, Request, SeriesItem, SeriesKind, TimeSeries,
};

/// Read a file from disk (see [`read`]) with the companion `.tNN` files
/// its run-files section announces, when they are beside it.
///
/// The size limit is [`DEFAULT_MAX_INPUT`] (256 MiB), or
/// `ATB_AUDIT_MAX_INPUT_MIB` when that environment variable is set.
pub fn read_path(path: impl AsRef<std::path::Path>) -> Result<AouFile, PathError> {
    let limit = std::env::var("ATB_AUDIT_MAX_INPUT_MIB")
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .map(|m| m.saturating_mul(1024 * 1024))
        .unwrap_or(DEFAULT_MAX_INPUT);
    read_path_with_limit(path, limit)
}

/// [`read_path`] with an explicit size limit in bytes.
pub fn read_path_with_limit(
    path: impl AsRef<std::path::Path>,
    limit: u64,
) -> Result<AouFile, PathError> {
    let path = path.as_ref();
    let meta = std::fs::metadata(path)
        .map_err(|e| PathError::Io(path.display().to_string(), e.to_string()))?;
    if meta.is_dir() {
        return Err(PathError::Io(
            path.display().to_string(),
            "is a directory, not a file".into(),
        ));
    }
    if meta.len() > limit {
        return Err(PathError::Read(
            path.display().to_string(),
            ReadError::TooLarge {
                size: meta.len(),
                limit,
            },
        ));
    }
    let bytes = std::fs::read(path)
        .map_err(|e| PathError::Io(path.display().to_string(), e.to_string()))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut file =
        read_named(&bytes, &name).map_err(|e| PathError::Read(path.display().to_string(), e))?;
    if let Some(dir) = path.parent() {
        let dir = if dir.as_os_str().is_empty() {
            std::path::Path::new(".")
        } else {
            dir
        };
        file.attach_companions(dir);
    }
    Ok(file)
}

/// [`read_path`]'s error: the file could not be opened, or not read as ATB output.
#[derive(Debug, thiserror::Error)]
pub enum PathError {
    #[error("{0}: {1}")]
    Io(String, String),
    #[error("{0}: {1}")]
    Read(String, ReadError),
}
