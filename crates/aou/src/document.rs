//! The whole file: [`AouFile`] and [`read`], which walks the pages and hands
//! each section to the parser of its card group.

use serde::{Deserialize, Serialize};

use crate::cards::a::{self, Header};
use crate::blocks::{self, BlockKind, NamedBlock};
use crate::cards::b::{
    self, ConvergenceInput, Joint, JointSpring, JointViscous, Segment, SlipJointUnlock, SubjectCard,
};
use crate::cards::c::{self, Vehicle, VehiclePath};
use crate::cards::d::{
    self, AdditionalEllipsoid, AppliedForce, ContactCounts, Plane, SpringDamper, Symmetry,
};
use crate::cards::e::{self, ForceFunction};
use crate::cards::f::{self, Harness, PlaneContact, SegmentContact};
use crate::cards::g::{self, HarnessPlay, InitialConditions, TimeHistoryRequest};
use crate::cursor::{Cursor, Warning};
use crate::error::{ReadError, Result};
use crate::run::{self, ConvergenceFailure, CpuTime, InjuryResults, RunFiles, Snapshot};
use crate::text::{split_lines, Line, Span};
use crate::th::{self, TablePage, TimeSeries};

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

/// An ATB `.aou` file read into typed structures. Field names and shapes are
/// the JSON contract documented in `docs/model.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AouFile {
    pub header: Header,
    /// Card B.1: title and counts.
    pub subject: Option<SubjectCard>,
    /// The articulated bodies the B.3 joints divide the segments into, the
    /// human subject among them (FORMAT.md §1.2 addition).
    pub bodies: atb_model::Bodies,
    pub segments: Vec<Segment>,
    pub joints: Vec<Joint>,
    pub joint_springs: Vec<JointSpring>,
    pub joint_viscous: Vec<JointViscous>,
    pub convergence_inputs: Vec<ConvergenceInput>,
    pub vehicles: Vec<Vehicle>,
    pub vehicle_paths: Vec<VehiclePath>,
    /// Segment numbers of the vehicles and of the ground (NVEH, NGRND).
    pub vehicle_segments: atb_model::VehicleSegments,
    /// Slip-joint unlock conditions (echo table read as rows).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub slip_joints: Vec<SlipJointUnlock>,
    /// Applied force/torque functions (D.9, echo rows).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub applied_forces: Vec<AppliedForce>,
    pub contact_counts: Option<ContactCounts>,
    pub planes: Vec<Plane>,
    pub ellipsoids: Vec<AdditionalEllipsoid>,
    pub symmetry: Option<Symmetry>,
    pub spring_dampers: Vec<SpringDamper>,
    pub functions: Vec<ForceFunction>,
    pub plane_contacts: Vec<PlaneContact>,
    pub segment_contacts: Vec<SegmentContact>,
    pub harness: Option<Harness>,
    pub initial_conditions: InitialConditions,
    pub time_history_requests: Vec<TimeHistoryRequest>,
    pub run_files: Option<RunFiles>,
    pub snapshots: Vec<Snapshot>,
    pub injury: Vec<InjuryResults>,
    pub cpu: Option<CpuTime>,
    /// HBPLAY harness-belt diagnostics printed during the run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub run_harness_play: Vec<HarnessPlay>,
    /// Sections kept as rows: known by title but not read field by field, or
    /// unfamiliar (see [`crate::blocks`]).
    #[serde(default)]
    pub blocks: Vec<NamedBlock>,
    /// Time-history pages printed inside the `.aou` (`Page: NN.pp`), as read;
    /// their rows are in `time_histories`.
    #[serde(skip)]
    pub table_pages: Vec<TablePage>,
    /// Every time-history series: those printed inside the `.aou` and those
    /// of the companion `.tNN` files found beside it.
    pub time_histories: Vec<TimeSeries>,
    /// Companion files the run announced, and whether they were found.
    pub companions: Vec<Companion>,
    pub diagnostics: Diagnostics,
    pub unparsed: Vec<UnparsedBlock>,
    /// Line number of the first line after the input echo (the run-files
    /// section), 0 when not found.
    pub echo_end_line: u32,
}

impl AouFile {
    /// The series of time-history unit `unit`.
    pub fn series(&self, unit: u32) -> Option<&TimeSeries> {
        self.time_histories.iter().find(|s| s.unit == unit)
    }

    /// Look for the companion `.tNN` files announced by the run-files section
    /// in `dir`, read those present, attach their series, and warn once about
    /// those missing (a user often receives the `.aou` alone).
    pub fn attach_companions(&mut self, dir: &std::path::Path) {
        let Some(rf) = &self.run_files else { return };
        let Some(base) = rf.time_history_base.clone() else {
            return;
        };
        let units = rf.announced_units();
        let span = rf.span;
        let mut missing = Vec::new();
        let first_new = self.time_histories.len();
        for unit in units {
            let name = format!("{base}.t{unit}");
            let candidates = [name.clone(), format!("{base}.T{unit}")];
            let found = candidates.iter().map(|n| dir.join(n)).find(|p| p.is_file());
            match found.map(|p| std::fs::read(&p)) {
                Some(Ok(bytes)) => {
                    let k = u16::try_from(self.companions.len()).unwrap_or(u16::MAX);
                    let (series, w) = th::read_time_histories(&bytes, &name);
                    for mut s in series {
                        s.source.span = s.source.span.in_file(k);
                        for r in s.rows.iter_mut().chain(s.pages.iter_mut()) {
                            *r = r.in_file(k);
                        }
                        if s.unit != unit {
                            self.warn(
                                s.source.span,
                                format!("{name} holds unit {} (expected {unit})", s.unit),
                            );
                        }
                        self.time_histories.push(s);
                    }
                    for x in w {
                        self.warn(x.span.in_file(k), format!("{name}: {}", x.message));
                    }
                    let lines = split_lines(&bytes).iter().map(|l| l.to_text()).collect();
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: true,
                        lines,
                    });
                }
                Some(Err(e)) => {
                    self.warn(span, format!("{name}: cannot be read: {e}"));
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: false,
                        lines: Vec::new(),
                    });
                }
                None => {
                    missing.push(name.clone());
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: false,
                        lines: Vec::new(),
                    });
                }
            }
        }
        if !missing.is_empty() {
            self.warn(
                span,
                format!(
                    "{} announced time-history file(s) not found beside the .aou: {}",
                    missing.len(),
                    missing.join(", ")
                ),
            );
        }
        crate::resolve::link_series(self, first_new);
    }

    /// Where a span points, for a reader: `page 13, line 407` in the `.aou`,
    /// or `2657_4.t31, line 61` in a companion file.
    pub fn cite(&self, span: Span) -> String {
        match span.file.and_then(|k| self.companions.get(usize::from(k))) {
            Some(c) => format!("{}, line {}", c.file, span.line),
            None => format!("page {}, line {}", span.page, span.line),
        }
    }

    pub(crate) fn warn(&mut self, span: Span, message: String) {
        let w = Warning { message, span };
        self.diagnostics.warnings.push(w.to_string());
        self.diagnostics.warning_details.push(w);
    }

    pub fn function(&self, number: i64) -> Option<&ForceFunction> {
        // A later definition replaces an earlier one (INPUT_FUNCTIONS).
        self.functions.iter().rev().find(|f| f.number == number)
    }

    pub fn plane(&self, number: i64) -> Option<&Plane> {
        self.planes.iter().find(|p| p.number == number)
    }

    pub fn segment(&self, index: i64) -> Option<&Segment> {
        self.segments.iter().find(|s| s.index == index)
    }

    pub fn joint(&self, index: i64) -> Option<&Joint> {
        self.joints.iter().find(|j| j.index == index)
    }

    /// Name of segment `index`: a body segment's symbol, `VEH`, `VEH1`… for
    /// vehicle segments, `GRND` for the ground.
    pub fn segment_name(&self, index: i64) -> Option<String> {
        if let Some(s) = self.segment(index) {
            return Some(s.symbol.clone());
        }
        if let Some(v) = self.vehicle_segments.vehicle_at(index) {
            return Some(v.name.clone());
        }
        if index == self.vehicle_segments.ground {
            return Some("GRND".into());
        }
        self.snapshots
            .iter()
            .flat_map(|s| s.tables.iter())
            .flat_map(|t| t.rows.iter())
            .find(|r| r.index == index)
            .map(|r| r.symbol.clone())
    }

    /// The sum of all printed segment weights, in force units (every body:
    /// see [`AouFile::bodies`] for the subject's own weight).
    pub fn total_weight(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.weight)
            .filter(|w| w.is_finite())
            .sum()
    }

    /// Every segment, vehicle and the ground placed at t = 0.
    pub fn initial_frames(&self) -> atb_model::frames::InitialFrames {
        atb_model::frames::initial_frames(
            &self.segments,
            &self.joints,
            &self.vehicles,
            &self.vehicle_segments,
            &self.initial_conditions,
        )
    }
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
        let bodies = atb_model::bodies::articulate(
            &header,
            &self.bcards.segments,
            &self.bcards.joints,
            &self.vehicles,
        );
        let vehicle_segments =
            atb_model::c::vehicle_segments(&self.bcards.segments, &self.vehicles);
        AouFile {
            header,
            subject: self.bcards.subject,
            bodies,
            segments: self.bcards.segments,
            joints: self.bcards.joints,
            joint_springs: self.bcards.joint_springs,
            joint_viscous: self.bcards.joint_viscous,
            convergence_inputs: self.bcards.convergence_inputs,
            vehicles: self.vehicles,
            vehicle_paths: self.vehicle_paths,
            vehicle_segments,
            slip_joints: self.bcards.slip_joints,
            applied_forces: self.applied_forces,
            contact_counts: self.contact_counts,
            planes: self.planes,
            ellipsoids: self.ellipsoids,
            symmetry: self.symmetry,
            spring_dampers: self.spring_dampers,
            functions: self.functions,
            plane_contacts: self.plane_contacts,
            segment_contacts: self.segment_contacts,
            harness: self.harness,
            initial_conditions: self.initial,
            time_history_requests: self.requests,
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
    } else if run::is_injury(l) || run::is_postprocessor_controls(l) {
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
