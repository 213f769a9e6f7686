//! What the model is: the articulated bodies of the B.3 joint tree, which of
//! them is a human (the standard 15-segment set), which is the subject the run
//! description speaks of, and what the others are (a bag, a ladder, a vehicle
//! built of segments and its wheels).
//!
//! Joint J always joins segment JNT(J) to segment J + 1. A joint with JNT = 0
//! (a *null joint*) connects nothing: segment J + 1 starts a new body with its
//! own six degrees of freedom (FORMAT.md §1.2 addition). So a model's bodies
//! follow from the joint table alone, and every count an audit reports about
//! "the subject" must be the count of the subject's body, not of the file: a
//! side-impact model with a 3 176 lb car built of segments beside a 105 lb
//! passenger has a 3 400 lb "total weight" that means nothing.

use serde::{Deserialize, Serialize};

use crate::{Header, Joint, Segment, Span, Units, Vehicle};

/// Names of the standard 15-segment human, in segment order (FORMAT.md
/// §1.2.x.4). A convention of the decks: ATB gives names no meaning.
pub const HUMAN_NAMES: [&str; 15] = [
    "LT", "CT", "UT", "N", "H", "RUL", "RLL", "RF", "LUL", "LLL", "LF", "RUA", "RLA", "LUA", "LLA",
];

/// JNT of the standard human's segments 2…15 (index k − 2), relative to the
/// body's first segment: P → 1, W → 2, NP → 3, HP → 4, RH → 1, RK → 6, …
const HUMAN_JNT: [i64; 14] = [1, 2, 3, 4, 1, 6, 7, 1, 9, 10, 3, 12, 3, 14];

/// What a body is, as far as the cards tell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    /// Holds the standard 15-segment human (by joint tree, or by names).
    Human,
    /// Heavy enough to be a vehicle (≥ 1 000 lb), e.g. a car body and wheels.
    Vehicle,
    /// Anything else: a bag, a ladder, a cushion.
    Object,
}

/// How the human set was recognised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HumanMatch {
    /// Fifteen consecutive segments whose joints follow the standard tree.
    JointTree,
    /// The standard names, in a body whose joints do not follow the tree.
    Names,
}

/// The standard human inside a body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HumanSet {
    /// The 15 segments in the standard order LT, CT, UT, N, H, RUL, … LLA.
    pub segments: Vec<i64>,
    /// Their weight (force units); other segments of the body not counted.
    pub weight: f64,
    /// Segments of the same body outside the standard set (jointed to it, e.g.
    /// hands or a held object): listed, not counted in `weight`.
    pub attached: Vec<i64>,
    pub matched_by: HumanMatch,
    /// Standing stature from the joint locations, when the set follows the
    /// joint tree (see [`stature`]).
    pub stature: Option<f64>,
}

/// One articulated body: a reference segment and every segment jointed to it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArticulatedBody {
    /// 1-based, in segment order.
    pub number: usize,
    /// `occupant 1`, `BAG`, `vehicle built of segments (CG and 4 wheels)`.
    pub name: String,
    pub kind: BodyKind,
    /// Segment 1, or the segment after a null joint: it carries the body's G.2 card.
    pub reference_segment: i64,
    pub segments: Vec<i64>,
    /// The real joints inside the body.
    pub joints: Vec<i64>,
    /// The null joint (JNT = 0) that starts the body; none for segment 1.
    pub null_joint: Option<i64>,
    /// Sum of the printed segment weights (force units).
    pub weight: f64,
    /// Segments whose weight the echo did not print (overflow): not in `weight`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub weight_not_printed: Vec<i64>,
    pub human: Option<HumanSet>,
    /// A C-card group (by vehicle index) prescribes this body's motion.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prescribed_by_vehicle: Option<usize>,
    /// B.2 row of the reference segment.
    pub span: Span,
}

impl ArticulatedBody {
    /// `segments 2–16`, or `segment 1` for a one-segment body.
    pub fn segment_range(&self) -> String {
        match (self.segments.first(), self.segments.last()) {
            (Some(a), Some(b)) if a == b => format!("segment {a}"),
            (Some(a), Some(b)) if (b - a + 1) as usize == self.segments.len() => {
                format!("segments {a}–{b}")
            }
            _ => format!(
                "segments {}",
                self.segments
                    .iter()
                    .map(|s| s.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// What the run description says about the person: weight and height, with
/// the text they were read from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct StatedSubject {
    /// Stated weight in pounds (`180 lb`, or `82 kg` converted).
    pub weight_lb: Option<f64>,
    /// Stated height in inches (`5 ft 4 in`, or `170 cm` converted).
    pub height_in: Option<f64>,
    /// The words they were read from (`180 lb`, `5 ft 4 in`).
    pub weight_text: Option<String>,
    pub height_text: Option<String>,
    /// Line of the description that stated them.
    pub span: Option<Span>,
}

/// The bodies of a model and which of them is the subject.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Bodies {
    pub list: Vec<ArticulatedBody>,
    /// Index into `list` of the subject: the human body whose weight the
    /// description states (within 2 %), else the first human body.
    pub subject: Option<usize>,
    /// How the subject was chosen, in one sentence.
    pub subject_reason: String,
    pub stated: StatedSubject,
}

impl Bodies {
    pub fn subject(&self) -> Option<&ArticulatedBody> {
        self.subject.and_then(|k| self.list.get(k))
    }

    /// The body that holds segment `index`.
    pub fn body_of(&self, index: i64) -> Option<&ArticulatedBody> {
        self.list.iter().find(|b| b.segments.contains(&index))
    }

    /// All human bodies.
    pub fn humans(&self) -> impl Iterator<Item = &ArticulatedBody> {
        self.list.iter().filter(|b| b.human.is_some())
    }
}

/// Divide the segments into bodies (FORMAT.md §1.2.x.2), recognise the humans,
/// name every body and pick the subject the description speaks of.
pub fn articulate(
    header: &Header,
    segments: &[Segment],
    joints: &[Joint],
    vehicles: &[Vehicle],
) -> Bodies {
    let stated = stated_subject(header);
    let mut list = split(segments, joints);
    let to_lb = header.units.force_to_lbf().unwrap_or(1.0);
    for b in &mut list {
        b.human = human_set(b, segments, joints);
        b.prescribed_by_vehicle = vehicles
            .iter()
            .position(|v| v.params.mseg == b.reference_segment && v.params.mseg > 0);
    }
    let heaviest_human = list
        .iter()
        .filter_map(|b| b.human.as_ref().map(|h| h.weight))
        .fold(0.0, f64::max);
    let mut human_no = 0;
    for b in &mut list {
        b.kind = if b.human.is_some() {
            BodyKind::Human
        } else if b.weight * to_lb >= 1000.0 && b.weight > 4.0 * heaviest_human {
            BodyKind::Vehicle
        } else {
            BodyKind::Object
        };
        b.name = match b.kind {
            BodyKind::Human => {
                human_no += 1;
                format!("occupant {human_no}")
            }
            BodyKind::Vehicle => vehicle_name(b, segments),
            BodyKind::Object => object_name(b, segments),
        };
    }
    let (subject, subject_reason) = pick_subject(&list, &stated, &header.units);
    Bodies {
        list,
        subject,
        subject_reason,
        stated,
    }
}

/// Reference segments and membership. A segment belongs to the body of its
/// joint's proximal segment (|JNT|; a negative JNT marks a flexible chain);
/// a segment after a null joint, or without a joint record, starts a body.
fn split(segments: &[Segment], joints: &[Joint]) -> Vec<ArticulatedBody> {
    let mut order: Vec<&Segment> = segments.iter().collect();
    order.sort_by_key(|s| s.index);
    let mut list: Vec<ArticulatedBody> = Vec::new();
    let mut body_of: std::collections::BTreeMap<i64, usize> = std::collections::BTreeMap::new();
    for s in order {
        let joint = joints.iter().find(|j| j.child == s.index);
        let parent = joint.map(|j| j.parent.abs()).filter(|p| *p > 0);
        let k = match parent.and_then(|p| body_of.get(&p).copied()) {
            Some(k) => k,
            None => {
                list.push(ArticulatedBody {
                    number: list.len() + 1,
                    name: String::new(),
                    kind: BodyKind::Object,
                    reference_segment: s.index,
                    segments: Vec::new(),
                    joints: Vec::new(),
                    null_joint: joint.filter(|j| j.parent == 0).map(|j| j.index),
                    weight: 0.0,
                    weight_not_printed: Vec::new(),
                    human: None,
                    prescribed_by_vehicle: None,
                    span: s.span,
                });
                list.len() - 1
            }
        };
        body_of.insert(s.index, k);
        if let Some(b) = list.get_mut(k) {
            b.segments.push(s.index);
            if let Some(j) = joint.filter(|j| j.parent != 0) {
                b.joints.push(j.index);
            }
            if s.weight.is_finite() {
                b.weight += s.weight;
            } else {
                b.weight_not_printed.push(s.index);
            }
        }
    }
    list
}

fn segment(segments: &[Segment], index: i64) -> Option<&Segment> {
    segments.iter().find(|s| s.index == index)
}

fn name_is(segments: &[Segment], index: i64, name: &str) -> bool {
    segment(segments, index).is_some_and(|s| s.symbol.trim() == name)
}

/// The standard human in a body: by the joint tree first (15 consecutive
/// segments from the reference segment whose JNT follow the standard table),
/// then by the standard names.
fn human_set(b: &ArticulatedBody, segments: &[Segment], joints: &[Joint]) -> Option<HumanSet> {
    let r = b.reference_segment;
    let base = r - 1;
    let parent_of = |seg: i64| joints.iter().find(|j| j.child == seg).map(|j| j.parent);
    let tree = (2..=15i64).all(|k| {
        let want = HUMAN_JNT.get((k - 2) as usize).copied().unwrap_or(0) + base;
        b.segments.contains(&(base + k)) && parent_of(base + k) == Some(want)
    }) && b.segments.contains(&r);
    let (set, matched_by) = if tree {
        (
            (1..=15).map(|k| base + k).collect::<Vec<_>>(),
            HumanMatch::JointTree,
        )
    } else {
        // By names: the first segment of the body with each standard name.
        let mut set = Vec::new();
        for name in HUMAN_NAMES {
            match b.segments.iter().find(|s| name_is(segments, **s, name)) {
                Some(s) => set.push(*s),
                None => return None,
            }
        }
        (set, HumanMatch::Names)
    };
    let weight = set
        .iter()
        .filter_map(|s| segment(segments, *s))
        .map(|s| s.weight)
        .filter(|w| w.is_finite())
        .sum();
    let attached = b
        .segments
        .iter()
        .filter(|s| !set.contains(s))
        .copied()
        .collect();
    let stature = if tree {
        stature(&set, segments, joints)
    } else {
        None
    };
    Some(HumanSet {
        segments: set,
        weight,
        attached,
        matched_by,
        stature,
    })
}

/// Standing stature of a standard human from its own geometry, in UNITL: the
/// z spans between the joints along head–neck–torso–right leg (the segments'
/// z axes are the standing vertical), the head top from the head ellipsoid
/// (centre z − c) and ankle-to-sole along the foot's x axis (the foot is
/// pitched 90° when standing, its x axis vertical). On the corpus humans this
/// gives the stated height to 0.01 in.
pub fn stature(set: &[i64], segments: &[Segment], joints: &[Joint]) -> Option<f64> {
    let seg = |k: usize| set.get(k - 1).and_then(|i| segment(segments, *i));
    // The joint whose distal segment is the k-th of the set.
    let joint_into = |k: usize| {
        set.get(k - 1)
            .and_then(|i| joints.iter().find(|j| j.child == *i))
    };
    let z = |v: [f64; 3]| v[2];
    let prox = |k: usize| joint_into(k).map(|j| z(j.location_parent));
    let dist = |k: usize| joint_into(k).map(|j| z(j.location_child));
    // LT: from the right hip (joint into 6, in LT's axes) to P (joint into 2).
    let lt = (prox(6)? - prox(2)?).abs();
    let ct = (dist(2)? - prox(3)?).abs();
    let ut = (dist(3)? - prox(4)?).abs();
    let n = (dist(4)? - prox(5)?).abs();
    let h = seg(5)?;
    let head = dist(5)? - (h.center[2] - h.semiaxes[2]);
    let rul = (dist(6)? - prox(7)?).abs();
    let rll = (dist(7)? - prox(8)?).abs();
    let f = seg(8)?;
    let foot = joint_into(8)?.location_child[0] - (f.center[0] - f.semiaxes[0]);
    let total = lt + ct + ut + n + head + rul + rll + foot;
    total.is_finite().then_some(total)
}

fn vehicle_name(b: &ArticulatedBody, segments: &[Segment]) -> String {
    let heaviest = b
        .segments
        .iter()
        .filter_map(|s| segment(segments, *s))
        .filter(|s| s.weight.is_finite())
        .max_by(|a, c| a.weight.total_cmp(&c.weight));
    let Some(h) = heaviest else {
        return "vehicle built of segments".into();
    };
    let wheels = b
        .segments
        .iter()
        .filter(|s| **s != h.index)
        .filter_map(|s| segment(segments, *s))
        .filter(|s| s.weight.is_finite() && s.weight <= 0.05 * h.weight)
        .count();
    if wheels > 0 {
        format!(
            "vehicle built of segments ({} and {wheels} wheel{})",
            h.symbol.trim(),
            if wheels == 1 { "" } else { "s" }
        )
    } else {
        format!("vehicle built of segments ({})", h.symbol.trim())
    }
}

fn object_name(b: &ArticulatedBody, segments: &[Segment]) -> String {
    let names: Vec<String> = b
        .segments
        .iter()
        .filter_map(|s| segment(segments, *s))
        .map(|s| s.symbol.trim().to_string())
        .collect();
    match names.as_slice() {
        [one] if !one.is_empty() => one.clone(),
        [] | [_] => format!("body {}", b.number),
        many => format!("object of {} segments ({})", many.len(), many.join(", ")),
    }
}

fn pick_subject(
    list: &[ArticulatedBody],
    stated: &StatedSubject,
    units: &Units,
) -> (Option<usize>, String) {
    let humans: Vec<usize> = list
        .iter()
        .enumerate()
        .filter(|(_, b)| b.human.is_some())
        .map(|(k, _)| k)
        .collect();
    let to_lb = units.force_to_lbf().unwrap_or(1.0);
    let weight_lb = |k: usize| {
        list.get(k)
            .and_then(|b| b.human.as_ref())
            .map(|h| h.weight * to_lb)
            .unwrap_or(f64::NAN)
    };
    match (humans.as_slice(), stated.weight_lb) {
        ([], _) => (None, "no body holds the standard 15-segment human".into()),
        ([only], _) => (Some(*only), "the only human body".into()),
        (many, Some(w)) => {
            let best = many.iter().copied().min_by(|a, b| {
                (weight_lb(*a) - w)
                    .abs()
                    .total_cmp(&(weight_lb(*b) - w).abs())
            });
            match best {
                Some(k) if (weight_lb(k) - w).abs() <= 0.02 * w => (
                    Some(k),
                    format!("the human body whose weight fits the stated {w} lb"),
                ),
                _ => (
                    many.first().copied(),
                    format!("no human body weighs the stated {w} lb; the first human body"),
                ),
            }
        }
        (many, None) => (
            many.first().copied(),
            "the first human body (the description states no weight)".into(),
        ),
    }
}

/// Weight and height stated in the run description (card A.1 lines):
/// `5 ft 4 in tall 180 lb`, `5'4" 180 lbs`, `170 cm 75 kg`, `1.70 m`.
pub fn stated_subject(header: &Header) -> StatedSubject {
    let mut out = StatedSubject::default();
    for (line, span) in header.description.iter().zip(header.description_spans) {
        let s = parse_stated(line);
        if out.weight_lb.is_none() && s.weight_lb.is_some() {
            out.weight_lb = s.weight_lb;
            out.weight_text = s.weight_text;
            out.span = Some(span);
        }
        if out.height_in.is_none() && s.height_in.is_some() {
            out.height_in = s.height_in;
            out.height_text = s.height_text;
            out.span.get_or_insert(span);
        }
    }
    out
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64, String),
    Word(String),
}

fn tokens(s: &str) -> Vec<Tok> {
    let mut out = Vec::new();
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    while let Some(&c) = chars.get(i) {
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while chars
                .get(i)
                .is_some_and(|d| d.is_ascii_digit() || *d == '.')
            {
                i += 1;
            }
            let text: String = chars.get(start..i).unwrap_or(&[]).iter().collect();
            let text = text.trim_end_matches('.').to_string();
            if let Ok(v) = text.parse::<f64>() {
                out.push(Tok::Num(v, text));
            }
        } else if c.is_alphabetic() {
            let start = i;
            while chars.get(i).is_some_and(|d| d.is_alphabetic()) {
                i += 1;
            }
            let w: String = chars.get(start..i).unwrap_or(&[]).iter().collect();
            out.push(Tok::Word(w.to_lowercase()));
        } else {
            match c {
                '\'' | '’' => out.push(Tok::Word("ft".into())),
                '"' | '”' => out.push(Tok::Word("in".into())),
                _ => {}
            }
            i += 1;
        }
    }
    out
}

/// One description line's stated weight and height.
fn parse_stated(line: &str) -> StatedSubject {
    let t = tokens(line);
    let mut out = StatedSubject::default();
    let word = |k: usize| match t.get(k) {
        Some(Tok::Word(w)) => Some(w.as_str()),
        _ => None,
    };
    let num = |k: usize| match t.get(k) {
        Some(Tok::Num(v, s)) => Some((*v, s.clone())),
        _ => None,
    };
    let mut k = 0;
    while k < t.len() {
        let Some((v, text)) = num(k) else {
            k += 1;
            continue;
        };
        let unit = word(k + 1).unwrap_or("");
        match unit {
            "ft" | "foot" | "feet" => {
                let mut inches = v * 12.0;
                let mut said = format!("{text} ft");
                let mut used = 2;
                if let Some((i, it)) = num(k + 2) {
                    if i < 12.0 {
                        inches += i;
                        said.push_str(&format!(" {it} in"));
                        used = if matches!(word(k + 3), Some("in" | "inch" | "inches")) {
                            4
                        } else {
                            3
                        };
                    }
                }
                if out.height_in.is_none() {
                    out.height_in = Some(inches);
                    out.height_text = Some(said);
                }
                k += used;
            }
            "in" | "inch" | "inches"
                if (40.0..=96.0).contains(&v) || word(k + 2) == Some("tall") =>
            {
                if out.height_in.is_none() {
                    out.height_in = Some(v);
                    out.height_text = Some(format!("{text} in"));
                }
                k += 2;
            }
            "cm" if (100.0..=230.0).contains(&v) => {
                if out.height_in.is_none() {
                    out.height_in = Some(v / 2.54);
                    out.height_text = Some(format!("{text} cm"));
                }
                k += 2;
            }
            "m" | "meter" | "meters" | "metre" | "metres" if (1.0..=2.5).contains(&v) => {
                if out.height_in.is_none() {
                    out.height_in = Some(v / 0.0254);
                    out.height_text = Some(format!("{text} m"));
                }
                k += 2;
            }
            "lb" | "lbs" | "pound" | "pounds" => {
                if out.weight_lb.is_none() {
                    out.weight_lb = Some(v);
                    out.weight_text = Some(format!("{text} lb"));
                }
                k += 2;
            }
            "kg" | "kilogram" | "kilograms" | "kgs" => {
                if out.weight_lb.is_none() {
                    out.weight_lb = Some(v * 2.204_622_62);
                    out.weight_text = Some(format!("{text} kg"));
                }
                k += 2;
            }
            _ => k += 1,
        }
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn stated_weights_and_heights() {
        let s = parse_stated("5 ft 4 in tall 180 lb adult female plaintiff");
        assert_eq!(s.height_in, Some(64.0));
        assert_eq!(s.weight_lb, Some(180.0));
        assert_eq!(s.height_text.as_deref(), Some("5 ft 4 in"));
        let s = parse_stated("5 ft 7 in tall 260 lb");
        assert_eq!((s.height_in, s.weight_lb), (Some(67.0), Some(260.0)));
        let s = parse_stated("5'4\" 180 lbs");
        assert_eq!((s.height_in, s.weight_lb), (Some(64.0), Some(180.0)));
        let s = parse_stated("male, 175 cm, 80 kg");
        assert!((s.height_in.unwrap() - 68.898).abs() < 1e-3);
        assert!((s.weight_lb.unwrap() - 176.37).abs() < 1e-2);
        let s = parse_stated("struck in 1998 at 25 mph");
        assert_eq!((s.height_in, s.weight_lb), (None, None));
        let s = parse_stated("6 ft tall 200-lb male");
        assert_eq!((s.height_in, s.weight_lb), (Some(72.0), Some(200.0)));
    }
}
