//! [`read`]: walk the pages of a listing and hand each section to the parser
//! of its card group; the result is an [`AouFile`].

use serde::{Deserialize, Serialize};

use crate::blocks::{self, BlockKind, NamedBlock};
use crate::cards::a::{self, Header};
use crate::cards::b::{self, SlipJointUnlock};
use crate::cards::c::{self, Vehicle, VehiclePath};
use crate::cards::d::{
    self, AdditionalEllipsoid, AppliedForce, ContactCounts, Plane, SpringDamper, Symmetry,
};
use crate::cards::e::{self, ForceFunction};
use crate::cards::f::{self, Harness, PlaneContact, SegmentContact};
use crate::cards::g::{self, HarnessPlay, InitialConditions, TimeHistoryRequest};
use crate::cursor::{Cursor, Warning};
use crate::error::{ReadError, Result};
use crate::file::AouFile;
use crate::run::{self, ConvergenceFailure, CpuTime, InjuryResults, RunFiles, Snapshot};
use crate::text::{split_lines, Line, Span};
use crate::th::{self, TablePage};
use atb_model::Cards;

/// A companion `.tNN` file announced by the run-files section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Companion {
    pub unit: u32,
    pub file: String,
    pub found: bool,
    /// The file's lines as printed (for citing them), when found.
    #[serde(skip)]
    pub lines: Vec<String>,
}

/// Lines the reader did not understand, kept verbatim with their place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnparsedBlock {
    pub span: Span,
    /// Where the block sits: `input echo` (Cards A–G) or `run output`.
    pub region: String,
    pub lines: Vec<String>,
}

/// What the reader noticed: integrator convergence failures and warnings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Diagnostics {
    pub convergence_failures: Vec<ConvergenceFailure>,
    /// Each warning as one line, `page P, line L: message`.
    pub warnings: Vec<String>,
    /// The same warnings with structured spans.
    pub warning_details: Vec<Warning>,
}

/// Default maximum input size (256 MiB).
pub const DEFAULT_MAX_INPUT: u64 = 256 * 1024 * 1024;

/// Read a whole `.aou` from its bytes.
///
/// Fails when the bytes are not an ATB listing (`ReadError::NotAtbOutput`),
/// when Cards A is missing, when a line of a known layout does not hold what
/// the layout requires, or when the file ends inside the input echo (the
/// model would be incomplete). A file that ends during the run's output
/// reads, with a warning (the run did not finish or the file was cut).
pub fn read(input: &[u8]) -> Result<AouFile> {
    read_with_limit(input, DEFAULT_MAX_INPUT)
}

/// [`read`], naming the file in the series' `source` (e.g. `sledout.aou`).
pub fn read_named(input: &[u8], name: &str) -> Result<AouFile> {
    read_impl(input, DEFAULT_MAX_INPUT, name)
}

/// [`read_named`] with an explicit size limit in bytes.
pub fn read_named_with_limit(input: &[u8], name: &str, max: u64) -> Result<AouFile> {
    read_impl(input, max, name)
}

pub fn read_with_limit(input: &[u8], max: u64) -> Result<AouFile> {
    read_impl(input, max, "<input>")
}

fn read_impl(input: &[u8], max: u64, name: &str) -> Result<AouFile> {
    if input.len() as u64 > max {
        return Err(ReadError::TooLarge {
            size: input.len() as u64,
            limit: max,
        });
    }
    if looks_binary(input) {
        return Err(ReadError::NotAtbOutput {
            reason: "the file is binary (control bytes outside text)".into(),
        });
    }
    let lines = split_lines(input);
    let mut cur = Cursor::new(&lines);
    let header = a::parse(&mut cur)?;
    let mut doc = Builder::default();
    let mut in_echo = true;
    let mut pending: Vec<Line<'_>> = Vec::new();
    while let Some(l) = cur.peek() {
        if l.is_blank()
            || crate::cursor::is_bare_page_header(&l, &[])
            || crate::cursor::is_bare_tag(&l)
        {
            cur.advance();
            continue;
        }
        let before = cur.pos;
        let claimed = dispatch(&mut cur, &l, &mut doc, &mut in_echo)?;
        if claimed && cur.pos > before {
            let echo = in_echo_of(&pending, doc.echo_end_line);
            flush(&mut pending, &mut doc, echo);
            continue;
        }
        // Not understood: keep it.
        pending.push(l);
        cur.pos = before + 1;
    }
    let echo = in_echo_of(&pending, doc.echo_end_line);
    flush(&mut pending, &mut doc, echo);
    let _ = in_echo;
    let mut warnings = cur.warnings;
    let (series, w) = th::build_series(&doc.table_pages, name);
    warnings.extend(w);
    let mut file = doc.finish(header, warnings);
    file.time_histories = series;
    crate::resolve::resolve(&mut file);
    crate::resolve::link_series(&mut file, 0);
    Ok(file)
}

fn in_echo_of(pending: &[Line<'_>], echo_end: u32) -> bool {
    pending
        .first()
        .is_some_and(|l| echo_end == 0 || l.number < echo_end)
}

/// Keep lines no parser claimed: each titled section among them becomes a
/// [`NamedBlock`] (split where a new title starts a section), anything
/// before the first title an [`UnparsedBlock`].
fn flush(pending: &mut Vec<Line<'_>>, doc: &mut Builder, echo: bool) {
    let region = if echo { "input echo" } else { "run output" };
    let starts_section = |l: &Line<'_>| {
        (l.starts_page() || l.bytes.first() == Some(&b'0') || (!echo && blocks::is_run_message(l)))
            && blocks::title_of(l).is_some()
    };
    let mut chunks: Vec<Vec<Line<'_>>> = Vec::new();
    for l in pending.drain(..) {
        match chunks.last_mut() {
            Some(c) if !starts_section(&l) => c.push(l),
            _ => chunks.push(vec![l]),
        }
    }
    for c in chunks {
        match blocks::block_of(&c, region) {
            Some(b) => {
                typed_rows(&b, doc);
                doc.blocks.push(b);
            }
            None => {
                if let Some(first) = c.first() {
                    doc.unparsed.push(UnparsedBlock {
                        span: first.span(),
                        region: region.into(),
                        lines: c.iter().map(|l| l.to_text()).collect(),
                    });
                }
            }
        }
    }
}

/// Rows of a block whose kind has a model type: slip-joint unlock
/// conditions (`J SYM values…`) and applied forces (segment, function, …).
fn typed_rows(b: &NamedBlock, doc: &mut Builder) {
    for r in b.rows.iter().skip(1) {
        let bytes = r.text.as_bytes();
        match b.kind {
            BlockKind::SlipJointUnlock => {
                let index = crate::fortran::field_int(bytes.get(..3).unwrap_or(&[]));
                let values = crate::fortran::numbers(bytes.get(8..).unwrap_or(&[]));
                if let (Ok(joint), Ok(values)) = (index, values) {
                    if !values.is_empty() {
                        doc.bcards.slip_joints.push(SlipJointUnlock {
                            joint,
                            symbol: crate::text::decode(crate::text::trim(
                                bytes.get(3..8).unwrap_or(&[]),
                            )),
                            values,
                            span: r.span,
                        });
                    }
                }
            }
            BlockKind::AppliedForces => {
                let v = &r.numbers;
                let int = |x: f64| x.fract() == 0.0 && x > 0.0;
                if let [seg, func, _, ..] = v.as_slice() {
                    if int(*seg) && int(*func) && v.len() >= 5 {
                        doc.applied_forces.push(AppliedForce {
                            segment: *seg as i64,
                            function: *func as i64,
                            values: v.clone(),
                            span: r.span,
                        });
                    }
                }
            }
            _ => {}
        }
    }
}

/// Text files hold printable bytes, line ends, tabs, form feeds and the
/// NUL runs ATB writes for blank names; anything else in quantity is binary.
fn looks_binary(input: &[u8]) -> bool {
    let sample = input.get(..input.len().min(64 * 1024)).unwrap_or(input);
    let control = sample
        .iter()
        .filter(|b| **b < 0x20 && !matches!(b, b'\n' | b'\r' | b'\t' | 0x0c | 0))
        .count();
    let nul = sample.iter().filter(|b| **b == 0).count();
    control * 100 > sample.len().max(1) || nul * 10 > sample.len().max(1)
}

#[derive(Default)]
struct Builder {
    bcards: b::BCards,
    vehicles: Vec<Vehicle>,
    vehicle_paths: Vec<VehiclePath>,
    contact_counts: Option<ContactCounts>,
    planes: Vec<Plane>,
    ellipsoids: Vec<AdditionalEllipsoid>,
    symmetry: Option<Symmetry>,
    spring_dampers: Vec<SpringDamper>,
    functions: Vec<ForceFunction>,
    plane_contacts: Vec<PlaneContact>,
    segment_contacts: Vec<SegmentContact>,
    harness: Option<Harness>,
    initial: InitialConditions,
    requests: Vec<TimeHistoryRequest>,
    run_files: Option<RunFiles>,
    snapshots: Vec<Snapshot>,
    injury: Vec<InjuryResults>,
    cpu: Option<CpuTime>,
    table_pages: Vec<TablePage>,
    convergence: Vec<ConvergenceFailure>,
    unparsed: Vec<UnparsedBlock>,
    blocks: Vec<NamedBlock>,
    applied_forces: Vec<AppliedForce>,
    run_harness_play: Vec<HarnessPlay>,
    echo_end_line: u32,
}

impl Builder {
    fn finish(self, header: Header, warnings: Vec<Warning>) -> AouFile {
        let mut cards = Cards::new(header);
        cards.subject = self.bcards.subject;
        cards.segments = self.bcards.segments;
        cards.joints = self.bcards.joints;
        cards.joint_springs = self.bcards.joint_springs;
        cards.joint_viscous = self.bcards.joint_viscous;
        cards.convergence_inputs = self.bcards.convergence_inputs;
        cards.slip_joints = self.bcards.slip_joints;
        cards.vehicles = self.vehicles;
        cards.contact_counts = self.contact_counts;
        cards.planes = self.planes;
        cards.ellipsoids = self.ellipsoids;
        cards.symmetry = self.symmetry;
        cards.spring_dampers = self.spring_dampers;
        cards.applied_forces = self.applied_forces;
        cards.functions = self.functions;
        cards.plane_contacts = self.plane_contacts;
        cards.segment_contacts = self.segment_contacts;
        cards.harness = self.harness;
        cards.initial_conditions = self.initial;
        cards.time_history_requests = self.requests;
        cards.derive();
        AouFile {
            cards,
            vehicle_paths: self.vehicle_paths,
            run_files: self.run_files,
            snapshots: self.snapshots,
            injury: self.injury,
            cpu: self.cpu,
            run_harness_play: self.run_harness_play,
            blocks: self.blocks,
            table_pages: self.table_pages,
            time_histories: Vec::new(),
            companions: Vec::new(),
            diagnostics: Diagnostics {
                convergence_failures: self.convergence,
                warnings: warnings.iter().map(|w| w.to_string()).collect(),
                warning_details: warnings,
            },
            unparsed: self.unparsed,
            echo_end_line: self.echo_end_line,
        }
    }
}

/// Hand the section that starts at `l` to its parser. Returns whether one
/// claimed it.
fn dispatch(
    cur: &mut Cursor<'_>,
    l: &Line<'_>,
    doc: &mut Builder,
    in_echo: &mut bool,
) -> Result<bool> {
    if b::is_b1(l) {
        b::parse_b1_b2(cur, &mut doc.bcards)?;
    } else if b::is_b3(l) {
        b::parse_b3(cur, &mut doc.bcards)?;
    } else if b::is_b4(l) {
        b::parse_b4(cur, &mut doc.bcards)?;
    } else if b::is_b5(l) {
        b::parse_b5(cur, &mut doc.bcards)?;
    } else if b::is_b6(l) {
        b::parse_b6(cur, &mut doc.bcards)?;
    } else if c::is_c(l) {
        doc.vehicles.push(c::parse(cur)?);
    } else if c::is_paths(l) {
        doc.vehicle_paths.extend(c::parse_paths(cur));
    } else if d::is_d1(l) {
        doc.contact_counts = Some(d::parse_d1(cur)?);
    } else if d::is_d2(l) {
        d::parse_d2(cur, &mut doc.planes)?;
    } else if d::is_d5(l) {
        d::parse_d5(cur, &mut doc.ellipsoids);
    } else if d::is_d7(l) {
        doc.symmetry = d::parse_d7(cur);
    } else if d::is_d8(l) {
        d::parse_d8(cur, &mut doc.spring_dampers);
    } else if e::is_e(l) {
        doc.functions.push(e::parse(cur)?);
    } else if f::is_f(l) {
        f::parse(cur, &mut doc.plane_contacts, &mut doc.segment_contacts)?;
    } else if f::is_f8(l) {
        doc.harness = Some(f::parse_f8(cur)?);
    } else if g::is_g(l) {
        g::parse(cur, &mut doc.initial);
    } else if g::is_h(l) {
        g::parse_h(cur, &mut doc.requests, &mut doc.initial.notes);
    } else if run::is_run_files(l) {
        *in_echo = false;
        doc.echo_end_line = l.number;
        doc.run_files = Some(run::parse_run_files(cur));
    } else if run::is_convergence(l) {
        if let Some(c) = run::parse_convergence(cur) {
            doc.convergence.push(c);
        }
    } else if run::is_snapshot(l) {
        doc.snapshots.extend(run::parse_snapshot(cur));
    } else if run::is_injury(l) || run::is_postprocessor_controls(cur) {
        doc.injury.extend(run::parse_injury(cur));
    } else if g::is_hbplay(l) {
        doc.run_harness_play.extend(g::parse_hbplay(cur));
    } else if run::is_cpu(l) {
        doc.cpu = run::parse_cpu(cur);
    } else if th::is_table_page(l) {
        doc.table_pages.push(th::parse_page(cur)?);
    } else {
        return Ok(false);
    }
    Ok(true)
}
