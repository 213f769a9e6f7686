//! Time histories: the tables ATB prints into the `.aou` (units 21…, pages
//! headed `Page: NN.pp`) and into companion `.tNN` files, read with one
//! grammar into typed [`TimeSeries`].
//!
//! A page is the common header (`Date:`, two `Run Description:` lines,
//! `Vehicle Deceleration:`, `Test Subject:` and `Page: NN.pp`), a title line,
//! item header lines (which points, segments, joints or panel/segment pairs the
//! column groups belong to), column names, a units line (`(msec) …`) and the
//! data rows. Continuation pages of a unit join into one series. Rows are read
//! by the fixed layout of their kind where FORMAT.md gives it (fields can run
//! together: `0.0.102E+020.000E+00`), by blank-separated numbers otherwise.

use serde::{Deserialize, Serialize};

use crate::cursor::{Cursor, Warning};
use crate::error::Result;
use crate::fortran::{field_real, numbers};
use crate::text::{split_lines, Line, Span};

/// One time-history page: its unit (`NN` of `Page: NN.pp`), its page within
/// the unit (`pp`), the header fields and the lines below the header.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TablePage {
    pub unit: u32,
    pub part: u32,
    pub date: String,
    pub description: [String; 2],
    pub vehicle: String,
    pub subject: String,
    /// Lines after the header, verbatim with their spans.
    pub lines: Vec<(Span, String)>,
    pub span: Span,
}

/// What a series holds (from its title).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeriesKind {
    /// H.1 point total acceleration (G).
    PointAcceleration,
    /// H.2 point relative velocity.
    PointVelocity,
    /// H.3 point relative displacement.
    PointDisplacement,
    /// H.4 segment angular acceleration.
    AngularAcceleration,
    /// H.5 segment relative angular velocity.
    AngularVelocity,
    /// H.6 segment relative angular displacement.
    AngularDisplacement,
    /// H.7 joint parameters.
    JointParameters,
    /// H.9 joint forces and torques (stored in lb and in·lb: ATB prints ×100).
    JointForce,
    /// H.10 body properties (centre of gravity, momenta, kinetic energy).
    BodyProperties,
    /// H.10 body inertia matrix.
    BodyInertia,
    /// Plane–segment contact forces.
    PlaneContact,
    /// Segment–segment contact forces.
    SegmentContact,
    /// Harness belt endpoint forces.
    HarnessBelt,
    /// Spring-damper forces.
    SpringDamper,
    /// A table whose kind is not typed yet: title, column labels and rows.
    Generic,
}

/// Who a group of columns belongs to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SeriesItem {
    /// A point on a segment (H.1–H.3), in a reference frame.
    Point {
        point: [f64; 3],
        segment: i64,
        segment_name: String,
        frame: String,
    },
    /// A segment (H.4–H.6), in a reference frame.
    Segment {
        segment: i64,
        segment_name: String,
        frame: String,
    },
    /// A joint (H.7).
    Joint {
        joint: i64,
        name: String,
    },
    /// H.9: force of joint `name` on segment `on`, resolved in `reference`.
    JointForce {
        name: String,
        on: String,
        reference: String,
        joint: Option<i64>,
    },
    /// H.10: a group of segments in a reference segment's frame.
    Body {
        label: String,
    },
    /// A plane–segment contact and the frame of its contact-point columns.
    /// `contact` indexes the F.1 card (`AouFile::plane_contacts`) when linked.
    PlaneContact {
        panel: i64,
        panel_name: String,
        segment: i64,
        segment_name: String,
        ellipsoid: i64,
        reference: String,
        contact: Option<usize>,
    },
    /// A harness belt endpoint.
    BeltPoint {
        label: String,
    },
    Other {
        label: String,
    },
}

impl SeriesItem {
    /// `point on 5 H (In GRND Reference)`, `P on CT in LT`,
    /// `panel 2 Floor_2 vs RF`.
    pub fn label(&self) -> String {
        match self {
            SeriesItem::Point {
                segment,
                segment_name,
                frame,
                ..
            } => format!("point on {segment} {segment_name} ({frame})"),
            SeriesItem::Segment {
                segment,
                segment_name,
                frame,
            } => format!("segment {segment} {segment_name} ({frame})"),
            SeriesItem::Joint { joint, name } => format!("joint {joint} {name}"),
            SeriesItem::JointForce {
                name,
                on,
                reference,
                ..
            } => format!("{name} on {on} in {reference}"),
            SeriesItem::PlaneContact {
                panel,
                panel_name,
                segment_name,
                ..
            } => format!("panel {panel} {panel_name} vs {segment_name}"),
            SeriesItem::Body { label }
            | SeriesItem::BeltPoint { label }
            | SeriesItem::Other { label } => label.clone(),
        }
    }
}

/// The peak of one printed channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelPeak {
    /// The item's label (`P on CT in LT`).
    pub item: String,
    pub column: String,
    pub unit: String,
    /// Largest magnitude, and the signed value there.
    pub peak: f64,
    pub signed: f64,
    pub time_ms: f64,
    pub span: Span,
}

/// A column: its name and unit as the file states them, and the item it
/// belongs to (index into `items`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    pub name: String,
    pub unit: String,
    pub item: Option<usize>,
}

/// Where a series was read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeriesSource {
    /// File name (`sledout.aou`, `2657_4.t31`).
    pub file: String,
    /// Span of the series' first page header.
    pub span: Span,
}

/// One unit's table: `time_ms[k]` and `values[c][k]` for column `c`;
/// `rows[k]` is the span of row k.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeSeries {
    pub unit: u32,
    pub kind: SeriesKind,
    pub title: String,
    pub source: SeriesSource,
    /// Item header, column-name and units lines of the first page, verbatim.
    pub heading: Vec<String>,
    pub items: Vec<SeriesItem>,
    pub columns: Vec<Column>,
    pub time_ms: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    pub rows: Vec<Span>,
    /// Spans of the pages the series was read from.
    pub pages: Vec<Span>,
    /// The input card(s) that asked for this table (`H.1` … `H.10`, the F.1
    /// cards with NOUT = 1, the D.8 spring-dampers, F.8): linked after
    /// reading. Empty when no card of the echo asks for it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub requested_by: Vec<Request>,
}

/// An input card that asked for a time history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Request {
    /// `H.1`, `F.1`, `D.8`, …
    pub card: String,
    pub span: Span,
}

impl TimeSeries {
    /// Index of the first column named `name` for item `item`.
    pub fn column(&self, item: usize, name: &str) -> Option<usize> {
        self.columns
            .iter()
            .position(|c| c.item == Some(item) && c.name == name)
    }

    /// Values of column `item`/`name`.
    pub fn series(&self, item: usize, name: &str) -> Option<&[f64]> {
        self.column(item, name)
            .and_then(|c| self.values.get(c))
            .map(|v| v.as_slice())
    }

    /// Every column's peak: the largest magnitude, its signed value, time
    /// and row (the front end's max-values table).
    pub fn peaks(&self) -> Vec<ChannelPeak> {
        self.columns
            .iter()
            .enumerate()
            .filter_map(|(c, col)| {
                let v = self.values.get(c)?;
                let (k, x) = v
                    .iter()
                    .enumerate()
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
                Some(ChannelPeak {
                    item: col
                        .item
                        .and_then(|i| self.items.get(i))
                        .map(|i| i.label())
                        .unwrap_or_default(),
                    column: col.name.clone(),
                    unit: col.unit.clone(),
                    peak: x.abs(),
                    signed: *x,
                    time_ms: self.time_ms.get(k).copied().unwrap_or(f64::NAN),
                    span: self.rows.get(k).copied().unwrap_or(self.source.span),
                })
            })
            .collect()
    }

    /// Row index at time `t_ms` (exact match as printed).
    pub fn row_at(&self, t_ms: f64) -> Option<usize> {
        self.time_ms.iter().position(|t| (*t - t_ms).abs() < 1e-9)
    }
}

pub(crate) fn is_table_page(l: &Line<'_>) -> bool {
    l.starts_page() && l.contains("Date:")
}

/// `Page: 21.01` / `PAGE: 31.00` on the second header line.
pub(crate) fn unit_and_part(l: &Line<'_>) -> Option<(u32, u32)> {
    let p = l.find("Page:").or_else(|| l.find("PAGE:"))? + 5;
    let t = l.text(p, l.bytes.len());
    let (u, part) = t.split_once('.')?;
    Some((u.trim().parse().ok()?, part.trim().parse().ok()?))
}

fn after_label(l: &Line<'_>, label: &str) -> String {
    match l.find(label) {
        Some(p) => {
            let start = p + label.len();
            // Stop before a `Page:` label on the same line.
            let end = l
                .find("Page:")
                .or_else(|| l.find("PAGE:"))
                .filter(|e| *e > start)
                .unwrap_or(l.bytes.len());
            l.text(start, end)
        }
        None => String::new(),
    }
}

/// Read one page: the five header lines, then every line up to the next page.
pub(crate) fn parse_page(cur: &mut Cursor<'_>) -> Result<TablePage> {
    let head = cur.expect_line("time-history page", "the `Date:` line")?;
    let mut page = TablePage {
        unit: 0,
        part: 0,
        date: after_label(&head, "Date:"),
        description: [String::new(), String::new()],
        vehicle: String::new(),
        subject: String::new(),
        lines: Vec::new(),
        span: head.span(),
    };
    for k in 0..4 {
        let Some(l) = cur.peek() else { break };
        if l.starts_page() {
            break;
        }
        if let Some((u, p)) = unit_and_part(&l) {
            page.unit = u;
            page.part = p;
        }
        match k {
            0 => page.description[0] = after_label(&l, "Run Description:"),
            1 => page.description[1] = after_label(&l, ""),
            2 => page.vehicle = after_label(&l, "Vehicle Deceleration:"),
            _ => page.subject = after_label(&l, "Test Subject:"),
        }
        cur.advance();
    }
    while let Some(l) = cur.peek() {
        if l.starts_page() {
            break;
        }
        page.lines.push((l.span(), l.to_text()));
        cur.advance();
    }
    if page.unit == 0 {
        cur.warn(
            page.span,
            "time-history page without a `Page: NN.pp` unit label",
        );
    }
    Ok(page)
}

/// Every page of a companion `.tNN` file (or any text holding such pages).
/// Lines outside pages are reported as warnings, never silently dropped.
pub fn read_pages(input: &[u8]) -> (Vec<TablePage>, Vec<Warning>) {
    let lines = split_lines(input);
    let mut cur = Cursor::new(&lines);
    let mut pages = Vec::new();
    while let Some(l) = cur.peek() {
        if is_table_page(&l) {
            match parse_page(&mut cur) {
                Ok(p) => pages.push(p),
                Err(_) => break,
            }
        } else {
            if !l.is_blank() {
                cur.warn(
                    l.span(),
                    format!("line outside a time-history page: {:?}", l.to_text().trim()),
                );
            }
            cur.advance();
        }
    }
    (pages, cur.warnings)
}

/// Read a companion file on its own: its pages joined into series.
pub fn read_time_histories(input: &[u8], file: &str) -> (Vec<TimeSeries>, Vec<Warning>) {
    let (pages, mut warnings) = read_pages(input);
    let (series, w) = build_series(&pages, file);
    warnings.extend(w);
    (series, warnings)
}

/// Join pages by unit (in page order) and read each unit's rows.
pub fn build_series(pages: &[TablePage], file: &str) -> (Vec<TimeSeries>, Vec<Warning>) {
    let mut warnings = Vec::new();
    let mut out: Vec<TimeSeries> = Vec::new();
    let mut layouts: Vec<Layout> = Vec::new();
    for page in pages {
        let body = Body::split(page);
        match out.iter().position(|s| s.unit == page.unit) {
            Some(i) => {
                let (Some(s), Some(layout)) = (out.get_mut(i), layouts.get(i)) else {
                    continue;
                };
                s.pages.push(page.span);
                read_rows(s, layout, &body, &mut warnings);
            }
            None => {
                let (mut s, layout) = start_series(page, &body, file);
                read_rows(&mut s, &layout, &body, &mut warnings);
                out.push(s);
                layouts.push(layout);
            }
        }
    }
    for s in &out {
        for (k, w) in s.time_ms.windows(2).enumerate() {
            if let (Some(a), Some(b)) = (w.first(), w.get(1)) {
                if b <= a {
                    let span = s.rows.get(k + 1).copied().unwrap_or(s.source.span);
                    warnings.push(Warning {
                        message: format!(
                            "unit {}: time {} ms {} the previous row's {} ms",
                            s.unit,
                            b,
                            if b == a { "repeats" } else { "goes back from" },
                            a
                        ),
                        span,
                    });
                }
            }
        }
        if s.time_ms.is_empty() {
            warnings.push(Warning {
                message: format!("unit {} ({}): no data rows", s.unit, s.title),
                span: s.source.span,
            });
        }
    }
    (out, warnings)
}

/// A page's lines split into heading (title, item and column lines) and data.
struct Body<'p> {
    title: Option<&'p (Span, String)>,
    heading: Vec<&'p (Span, String)>,
    data: Vec<&'p (Span, String)>,
}

fn is_data_line(text: &str) -> bool {
    let t = text.trim_start();
    // A data row starts with the time and holds only numbers.
    t.chars()
        .next()
        .is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '.')
        && numbers(text.as_bytes()).is_ok_and(|v| v.len() >= 2)
}

impl<'p> Body<'p> {
    fn split(page: &'p TablePage) -> Body<'p> {
        let mut title = None;
        let mut heading = Vec::new();
        let mut data = Vec::new();
        for line in &page.lines {
            let text = line.1.get(1..).unwrap_or("").trim();
            if data.is_empty() && !is_data_line(&line.1) {
                if text.is_empty() {
                    continue;
                }
                if title.is_none() {
                    title = Some(line);
                } else {
                    heading.push(line);
                }
            } else if !line.1.trim().is_empty() {
                data.push(line);
            }
        }
        Body {
            title,
            heading,
            data,
        }
    }
}

/// How a kind's rows are laid out: fixed fields (skip, width) after the time
/// (`F9.3`), per item, or blank-separated numbers.
#[derive(Clone)]
enum Layout {
    Fixed {
        per_item: Vec<(usize, usize)>,
        items: usize,
        scale: Vec<f64>,
    },
    Free {
        columns: usize,
    },
}

fn title_kind(title: &str) -> SeriesKind {
    let t = title;
    if t.contains("Point Total Acceleration") {
        SeriesKind::PointAcceleration
    } else if t.contains("Point Rel. Velocity") {
        SeriesKind::PointVelocity
    } else if t.contains("Point Rel.") && t.contains("Displacement") {
        SeriesKind::PointDisplacement
    } else if t.contains("Segment Angular Acceleration") {
        SeriesKind::AngularAcceleration
    } else if t.contains("Angular Velocity") {
        SeriesKind::AngularVelocity
    } else if t.contains("Angular Displacement") {
        SeriesKind::AngularDisplacement
    } else if t.contains("Joint Parameters") {
        SeriesKind::JointParameters
    } else if t.contains("Joint Forces & Torques") {
        SeriesKind::JointForce
    } else if t.contains("Body Properties - Inertia Matrix") {
        SeriesKind::BodyInertia
    } else if t.contains("Body Properties") {
        SeriesKind::BodyProperties
    } else if t.contains("Segment Panels vs. Segments") {
        SeriesKind::PlaneContact
    } else if t.contains("Contact Forces") && t.contains("Segments") {
        SeriesKind::SegmentContact
    } else if t.contains("Harness") && t.contains("Belt") {
        SeriesKind::HarnessBelt
    } else if t.contains("Spring") && t.contains("Damper") {
        SeriesKind::SpringDamper
    } else {
        SeriesKind::Generic
    }
}

/// Parenthesised unit labels on a line: `(IN. )` → `IN.`.
fn paren_units(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(o) = rest.find('(') {
        let Some(c) = rest.get(o..).and_then(|r| r.find(')')) else {
            break;
        };
        let inner = rest.get(o + 1..o + c).unwrap_or("").trim().to_string();
        out.push(inner);
        rest = rest.get(o + c + 1..).unwrap_or("");
    }
    out
}

fn column_unit_line<'a>(heading: &[&'a (Span, String)]) -> Option<&'a str> {
    heading
        .iter()
        .rev()
        .find(|l| l.1.contains("(msec)") || l.1.contains("(MSEC)"))
        .map(|l| l.1.as_str())
}

fn start_series(page: &TablePage, body: &Body<'_>, file: &str) -> (TimeSeries, Layout) {
    let title = body
        .title
        .map(|t| t.1.get(1..).unwrap_or("").trim().to_string())
        .unwrap_or_default();
    let kind = title_kind(&title);
    let heading: Vec<String> = body
        .heading
        .iter()
        .map(|l| l.1.trim_end().to_string())
        .collect();
    let mut s = TimeSeries {
        unit: page.unit,
        kind,
        title,
        source: SeriesSource {
            file: file.to_string(),
            span: page.span,
        },
        heading,
        items: Vec::new(),
        columns: vec![],
        time_ms: Vec::new(),
        values: Vec::new(),
        rows: Vec::new(),
        pages: vec![page.span],
        requested_by: Vec::new(),
    };
    let units_line = column_unit_line(&body.heading).unwrap_or("");
    let units = paren_units(units_line);
    let all_heading = s.heading.join("\n");
    let layout = match kind {
        SeriesKind::PointAcceleration
        | SeriesKind::PointVelocity
        | SeriesKind::PointDisplacement
        | SeriesKind::AngularAcceleration
        | SeriesKind::AngularVelocity
        | SeriesKind::AngularDisplacement => {
            let unit = paren_units(&s.title).into_iter().next().unwrap_or_default();
            s.items = vector_items(&s.heading, kind);
            let names: [&str; 4] = if kind == SeriesKind::AngularDisplacement {
                ["Yaw", "Pitch", "Roll", "Res"]
            } else {
                ["X", "Y", "Z", "Res"]
            };
            for i in 0..s.items.len() {
                for n in names {
                    s.columns.push(Column {
                        name: n.into(),
                        unit: unit.clone(),
                        item: Some(i),
                    });
                }
            }
            Layout::Fixed {
                per_item: vec![(3, 9), (0, 9), (0, 9), (0, 9)],
                items: s.items.len(),
                scale: vec![1.0; 4],
            }
        }
        SeriesKind::JointParameters => {
            s.items = joint_items(&s.heading);
            let torque = paren_units(
                s.heading
                    .iter()
                    .find(|h| h.contains("Torque"))
                    .map(|h| h.as_str())
                    .unwrap_or(""),
            );
            let tu = torque
                .get(1)
                .cloned()
                .or_else(|| torque.first().cloned())
                .unwrap_or_default();
            for i in 0..s.items.len() {
                for (n, u) in [
                    ("State", ""),
                    ("Flexure", "deg"),
                    ("Azimuth", "deg"),
                    ("Torsion", "deg"),
                    ("Spring", tu.as_str()),
                    ("Viscous", tu.as_str()),
                    ("Res.", tu.as_str()),
                ] {
                    s.columns.push(Column {
                        name: n.into(),
                        unit: u.into(),
                        item: Some(i),
                    });
                }
            }
            Layout::Fixed {
                per_item: vec![(0, 5), (0, 9), (0, 9), (0, 9), (2, 9), (0, 9), (0, 9)],
                items: s.items.len(),
                scale: vec![1.0; 7],
            }
        }
        SeriesKind::JointForce => {
            s.items = vec![joint_force_item(&s.title)];
            // "( LB. 10**2)" and "( IN.- LB. 10**2)": strip the scale, apply it.
            let groups = paren_units(&all_heading);
            let strip = |u: &str| u.replace("10**2", "").trim().to_string();
            let fu = groups
                .iter()
                .find(|g| g.contains("10**2"))
                .map(|g| strip(g))
                .unwrap_or_default();
            let tu = groups
                .iter()
                .filter(|g| g.contains("10**2"))
                .nth(1)
                .map(|g| strip(g))
                .unwrap_or_default();
            for (n, u) in [
                ("Force X", &fu),
                ("Force Y", &fu),
                ("Force Z", &fu),
                ("Torque X", &tu),
                ("Torque Y", &tu),
                ("Torque Z", &tu),
            ] {
                s.columns.push(Column {
                    name: n.into(),
                    unit: u.clone(),
                    item: Some(0),
                });
            }
            Layout::Fixed {
                per_item: vec![(3, 9), (0, 9), (0, 9), (3 + 2, 10), (2, 10), (2, 10)],
                items: 1,
                scale: vec![100.0; 6],
            }
        }
        SeriesKind::PlaneContact => {
            s.items = contact_items(&s.heading);
            let len = units.get(1).cloned().unwrap_or_default();
            let force = units.get(2).cloned().unwrap_or_default();
            for i in 0..s.items.len() {
                for (n, u) in [
                    ("Deflection", &len),
                    ("Normal Force", &force),
                    ("Friction Force", &force),
                    ("Resultant Force", &force),
                    ("X", &len),
                    ("Y", &len),
                    ("Z", &len),
                ] {
                    s.columns.push(Column {
                        name: n.into(),
                        unit: u.clone(),
                        item: Some(i),
                    });
                }
            }
            Layout::Fixed {
                per_item: vec![(0, 9), (0, 9), (0, 9), (0, 9), (0, 8), (0, 8), (0, 8)],
                items: s.items.len(),
                scale: vec![1.0; 7],
            }
        }
        SeriesKind::SegmentContact => {
            // SSF(1:10): `2F9.3, 3F9.2, 3F8.3, 2X, 3F8.3` (FORMAT.md §4.5). The
            // heading and the meaning of the second vector are not confirmed.
            s.items = vec![SeriesItem::Other {
                label: s
                    .heading
                    .first()
                    .map(|h| h.trim().to_string())
                    .unwrap_or_default(),
            }];
            let len = units.get(1).cloned().unwrap_or_default();
            let force = units.get(2).cloned().unwrap_or_default();
            for (n, u) in [
                ("Deflection", &len),
                ("Normal Force", &force),
                ("Friction Force", &force),
                ("Resultant Force", &force),
                ("Vector 1 X", &len),
                ("Vector 1 Y", &len),
                ("Vector 1 Z", &len),
                ("Vector 2 X", &len),
                ("Vector 2 Y", &len),
                ("Vector 2 Z", &len),
            ] {
                s.columns.push(Column {
                    name: n.into(),
                    unit: u.clone(),
                    item: Some(0),
                });
            }
            Layout::Fixed {
                per_item: vec![
                    (0, 9),
                    (0, 9),
                    (0, 9),
                    (0, 9),
                    (0, 8),
                    (0, 8),
                    (0, 8),
                    (2, 8),
                    (0, 8),
                    (0, 8),
                ],
                items: 1,
                scale: vec![1.0; 10],
            }
        }
        _ => {
            // Generic (and kinds typed by column count only): one column per
            // number of the first data row, named by position, with the unit
            // labels of the units line when they line up.
            let n = body
                .data
                .first()
                .and_then(|l| numbers(l.1.as_bytes()).ok())
                .map(|v| v.len())
                .unwrap_or(1);
            let labels: Vec<String> = units.iter().skip(1).cloned().collect();
            if kind == SeriesKind::HarnessBelt {
                for l in &s.heading {
                    if l.contains("Point No.") {
                        for part in l.split("Point No.").skip(1) {
                            s.items.push(SeriesItem::BeltPoint {
                                label: format!("Point No. {}", part.trim()),
                            });
                        }
                    }
                }
            } else if kind == SeriesKind::BodyProperties || kind == SeriesKind::BodyInertia {
                s.items.push(SeriesItem::Body {
                    label: s.title.clone(),
                });
            }
            // Units of H.10: the heading's parenthesised groups in order
            // (centre of gravity, linear momentum, angular momentum, energy).
            let heading_units: Vec<String> = s
                .heading
                .iter()
                .flat_map(|h| paren_units(h))
                .filter(|u| u != "msec" && u != "MSEC")
                .collect();
            let body_names = [
                "CG X",
                "CG Y",
                "CG Z",
                "Linear Momentum X",
                "Linear Momentum Y",
                "Linear Momentum Z",
                "Angular Momentum X",
                "Angular Momentum Y",
                "Angular Momentum Z",
                "Kinetic Energy Linear",
                "Kinetic Energy Angular",
                "Kinetic Energy Total",
            ];
            let inertia_names = ["Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Izx"];
            for c in 1..n {
                let (name, item) = match kind {
                    SeriesKind::HarnessBelt => (
                        if c % 2 == 1 { "Strain" } else { "Force" }.to_string(),
                        Some((c - 1) / 2),
                    ),
                    SeriesKind::BodyProperties if n == 13 => (
                        body_names.get(c - 1).copied().unwrap_or("").to_string(),
                        Some(0),
                    ),
                    SeriesKind::BodyInertia if n == 7 => (
                        inertia_names.get(c - 1).copied().unwrap_or("").to_string(),
                        Some(0),
                    ),
                    _ => (format!("column {}", c), s.items.first().map(|_| 0)),
                };
                let unit = match kind {
                    SeriesKind::BodyProperties if n == 13 => heading_units
                        .iter()
                        .filter(|u| !u.starts_with("VEH") && !u.is_empty())
                        .nth((c - 1) / 3)
                        .cloned()
                        .unwrap_or_default(),
                    SeriesKind::BodyInertia => heading_units.last().cloned().unwrap_or_default(),
                    _ => labels.get(c - 1).cloned().unwrap_or_default(),
                };
                s.columns.push(Column { name, unit, item });
            }
            Layout::Free {
                columns: n.saturating_sub(1),
            }
        }
    };
    s.values = vec![Vec::new(); s.columns.len()];
    (s, layout)
}

/// Items of H.1–H.6: one group per "Segment No." on the item lines, with the
/// point (H.1–H.3) and the frame ("In VEH  Reference", "Accelerometer (1G)").
fn vector_items(heading: &[String], kind: SeriesKind) -> Vec<SeriesItem> {
    let seg_line = heading.iter().find(|h| h.contains("Segment No."));
    let Some(seg_line) = seg_line else {
        return Vec::new();
    };
    let segs: Vec<(i64, String)> = seg_line
        .split("Segment No.")
        .skip(1)
        .map(|part| {
            let (num, name) = part
                .split_once('-')
                .map(|(a, b)| (a, b))
                .unwrap_or((part, ""));
            // "-5 -  H" for an accelerometer point: the sign sits on the number.
            let (num, name) = if num.trim().is_empty() {
                let (n2, rest) = name.split_once('-').unwrap_or((name, ""));
                (format!("-{}", n2.trim()), rest.trim().to_string())
            } else {
                (num.trim().to_string(), name.trim().to_string())
            };
            (num.parse().unwrap_or(0), name)
        })
        .collect();
    let frame_line = heading
        .iter()
        .find(|h| h.contains("Reference") || h.contains("Accelerometer"));
    let frames: Vec<String> = frame_line.map(|l| frame_groups(l)).unwrap_or_default();
    let points: Vec<[f64; 3]> = heading
        .iter()
        .find(|h| h.contains("Point ("))
        .map(|l| {
            l.split("Point (")
                .skip(1)
                .map(|p| {
                    let inner = p.split(')').next().unwrap_or("");
                    let v: Vec<f64> = inner
                        .split(',')
                        .filter_map(|x| x.trim().parse().ok())
                        .collect();
                    [
                        v.first().copied().unwrap_or(0.0),
                        v.get(1).copied().unwrap_or(0.0),
                        v.get(2).copied().unwrap_or(0.0),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    let is_point = matches!(
        kind,
        SeriesKind::PointAcceleration | SeriesKind::PointVelocity | SeriesKind::PointDisplacement
    );
    segs.into_iter()
        .enumerate()
        .map(|(i, (segment, segment_name))| {
            let frame = frames.get(i).cloned().unwrap_or_default();
            if is_point {
                SeriesItem::Point {
                    point: points.get(i).copied().unwrap_or([0.0; 3]),
                    segment,
                    segment_name,
                    frame,
                }
            } else {
                SeriesItem::Segment {
                    segment,
                    segment_name,
                    frame,
                }
            }
        })
        .collect()
}

/// The frames of a heading line: `In  UT  Reference`, `Accelerometer (1G)`,
/// in the order printed.
fn frame_groups(line: &str) -> Vec<String> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(w) = words.get(i) {
        if *w == "In" {
            let mut j = i + 1;
            let mut name = Vec::new();
            while let Some(x) = words.get(j) {
                if *x == "Reference" {
                    break;
                }
                name.push(*x);
                j += 1;
            }
            out.push(format!("In {} Reference", name.join(" ")));
            i = j + 1;
        } else if w.starts_with("Accelerometer") {
            match words.get(i + 1).filter(|n| n.starts_with('(')) {
                Some(n) => {
                    out.push(format!("{w} {n}"));
                    i += 2;
                }
                None => {
                    out.push((*w).to_string());
                    i += 1;
                }
            }
        } else {
            i += 1;
        }
    }
    out
}

fn joint_items(heading: &[String]) -> Vec<SeriesItem> {
    let Some(l) = heading.iter().find(|h| h.contains("Joint No.")) else {
        return Vec::new();
    };
    l.split("Joint No.")
        .skip(1)
        .map(|p| {
            let (num, name) = p.split_once('-').unwrap_or((p, ""));
            SeriesItem::Joint {
                joint: num.trim().parse().unwrap_or(0),
                name: name.trim().to_string(),
            }
        })
        .collect()
}

/// `HP Joint Forces & Torques on  H   in  H   Reference`.
fn joint_force_item(title: &str) -> SeriesItem {
    let (name, rest) = title
        .split_once("Joint Forces & Torques on")
        .unwrap_or(("", title));
    let (on, rest) = rest.split_once(" in ").unwrap_or((rest, ""));
    let reference = rest.trim().strip_suffix("Reference").unwrap_or(rest).trim();
    SeriesItem::JointForce {
        name: name.trim().into(),
        on: on.trim().into(),
        reference: reference.into(),
        joint: None,
    }
}

/// `PANEL  2 (Floor_2             ) VS SEG  8 (RF  )  ELLIP  8` groups, and
/// the `(RF   Reference)` frames of their contact-point columns.
fn contact_items(heading: &[String]) -> Vec<SeriesItem> {
    let Some(l) = heading.iter().find(|h| h.contains("PANEL")) else {
        return Vec::new();
    };
    let refs: Vec<String> = heading
        .iter()
        .find(|h| h.contains("Reference)"))
        .map(|h| {
            h.split("Reference)")
                .filter_map(|p| p.rsplit('(').next().filter(|_| p.contains('(')))
                .map(|s| s.trim().to_string())
                .collect()
        })
        .unwrap_or_default();
    // PANEL I3 ' (' A20 ') VS SEG' I3 ' (' A4 ')  ELLIP' I3, repeated. The
    // names are fixed-width, so a name holding "PANEL" does not confuse us.
    let b = l.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(rel) = b.get(i..).and_then(|r| crate::text::find(r, "PANEL")) {
        let p = i + rel + "PANEL".len();
        let Some(open) = b
            .get(p..)
            .and_then(|r| r.iter().position(|c| *c == b'('))
            .map(|o| p + o)
        else {
            break;
        };
        let Ok(panel) = crate::fortran::field_int(b.get(p..open).unwrap_or(&[])) else {
            i = p;
            continue;
        };
        let panel_name = crate::text::decode(crate::text::trim_end(
            b.get(open + 1..(open + 21).min(b.len())).unwrap_or(&[]),
        ));
        let rest_at = (open + 22).min(b.len());
        let rest = l.get(rest_at..).unwrap_or("");
        let num_after = |s: &str, key: &str| -> (i64, usize) {
            let Some(k) = s.find(key) else {
                return (0, s.len());
            };
            let tail = &s[k + key.len()..];
            let digits: String = tail
                .trim_start()
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '-')
                .collect();
            (digits.parse().unwrap_or(0), k + key.len())
        };
        let (segment, seg_at) = num_after(rest, "VS SEG");
        let segment_name = rest
            .get(seg_at..)
            .and_then(|r| {
                r.split_once('(')
                    .and_then(|(_, r)| r.split_once(')'))
                    .map(|(a, _)| a.trim().to_string())
            })
            .unwrap_or_default();
        let (ellipsoid, ell_at) = num_after(rest, "ELLIP");
        out.push(SeriesItem::PlaneContact {
            panel,
            panel_name,
            segment,
            segment_name,
            ellipsoid,
            reference: refs.get(out.len()).cloned().unwrap_or_default(),
            contact: None,
        });
        i = rest_at + ell_at;
    }
    out
}

fn read_rows(s: &mut TimeSeries, layout: &Layout, body: &Body<'_>, warnings: &mut Vec<Warning>) {
    let ncol = s.columns.len();
    for (span, text) in &body.data {
        let bytes = text.as_bytes();
        let row: std::result::Result<(f64, Vec<f64>), String> = match layout {
            Layout::Fixed {
                per_item,
                items,
                scale,
            } => read_fixed_row(bytes, per_item, *items, scale),
            Layout::Free { columns } => match numbers(bytes) {
                Ok(v) if v.len() == columns + 1 => Ok((
                    v.first().copied().unwrap_or(f64::NAN),
                    v.into_iter().skip(1).collect(),
                )),
                Ok(v) => Err(format!(
                    "{} numbers where {} are expected",
                    v.len(),
                    columns + 1
                )),
                Err((c, t)) => Err(format!("column {}: {t:?} is not a number", c + 1)),
            },
        };
        match row {
            Ok((t, vals)) if vals.len() == ncol => {
                s.time_ms.push(t);
                for (c, v) in vals.into_iter().enumerate() {
                    if let Some(col) = s.values.get_mut(c) {
                        col.push(v);
                    }
                }
                s.rows.push(*span);
            }
            Ok((_, vals)) => warnings.push(Warning {
                message: format!(
                    "unit {}: row has {} values, the table has {ncol} columns; row not used",
                    s.unit,
                    vals.len()
                ),
                span: *span,
            }),
            Err(e) => warnings.push(Warning {
                message: format!("unit {}: row not read ({e}); earlier rows kept", s.unit),
                span: *span,
            }),
        }
    }
}

/// A fixed-layout row: `F9.3` time, then `items` × `per_item` fields
/// (blank columns to skip, width). Falls back to blank-separated numbers
/// when the columns are shifted but the count is right.
/// A printed value times its heading's scale (`10**2`), as the decimal the
/// print means: 1.067 × 100 is 106.7, not 106.69999999999999.
fn scaled(v: f64, scale: f64) -> f64 {
    if scale == 1.0 || v == 0.0 || !v.is_finite() {
        return v * scale;
    }
    let x = v * scale;
    let digits = 12 - x.abs().log10().floor() as i32;
    let m = 10f64.powi(digits);
    (x * m).round() / m
}

fn read_fixed_row(
    b: &[u8],
    per_item: &[(usize, usize)],
    items: usize,
    scale: &[f64],
) -> std::result::Result<(f64, Vec<f64>), String> {
    let expected = per_item.len() * items;
    let time =
        field_real(b.get(..9.min(b.len())).unwrap_or(&[])).map_err(|e| format!("time: {e}"))?;
    let mut at = 9;
    let mut vals = Vec::with_capacity(expected);
    let mut fixed_ok = true;
    'outer: for _ in 0..items {
        for (k, (skip, w)) in per_item.iter().enumerate() {
            at += skip;
            let end = at + w;
            if end > b.len() + w {
                fixed_ok = false;
                break 'outer;
            }
            let f = b.get(at.min(b.len())..end.min(b.len())).unwrap_or(&[]);
            match field_real(f) {
                Ok(v) => vals.push(scaled(v, scale.get(k).copied().unwrap_or(1.0))),
                Err(_) => {
                    fixed_ok = false;
                    break 'outer;
                }
            }
            at = end;
        }
    }
    if fixed_ok && crate::text::trim(b.get(at.min(b.len())..).unwrap_or(&[])).is_empty() {
        return Ok((time, vals));
    }
    match numbers(b) {
        Ok(v) if v.len() == expected + 1 => Ok((
            time,
            v.into_iter()
                .skip(1)
                .enumerate()
                .map(|(i, x)| {
                    scaled(
                        x,
                        scale.get(i % per_item.len().max(1)).copied().unwrap_or(1.0),
                    )
                })
                .collect(),
        )),
        Ok(v) => Err(format!(
            "{} of {} values",
            v.len().saturating_sub(1),
            expected
        )),
        Err((c, t)) => Err(format!("column {}: {t:?} is not a number", c + 1)),
    }
}
