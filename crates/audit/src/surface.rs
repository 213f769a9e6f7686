//! What kind of surface a contact plane is, from its name (or the config):
//! seat backs, headrests and cushions are compliant and have plausible
//! stiffness ranges; floors, walls and rigid panels are exempt.

use crate::Thresholds;

pub fn kind_of(name: &str, t: &Thresholds) -> String {
    let up = name.to_ascii_uppercase();
    for (pat, kind) in &t.surfaces {
        if up.contains(&pat.to_ascii_uppercase()) {
            return kind.clone();
        }
    }
    let has = |w: &str| up.contains(w);
    if has("HEAD") && (has("REST") || has("PAD")) || has("HEADREST") {
        "headrest".into()
    } else if (has("BACK") && !has("BACKGROUND")) || has("BACKREST") || has("SEATBACK") {
        if has("SIDE") {
            "rigid".into()
        } else {
            "seat_back".into()
        }
    } else if has("SIDE") || has("FRONT") {
        "rigid".into()
    } else if has("CUSHION") || has("SEAT") {
        "seat_cushion".into()
    } else if [
        "FLOOR", "GROUND", "WALL", "PEDAL", "DASH", "DOOR", "LADDER", "STEP", "ROOF", "PANEL",
        "BRICK", "GLASS",
    ]
    .iter()
    .any(|w| has(w))
    {
        "rigid".into()
    } else {
        "other".into()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        let t = Thresholds::default();
        assert_eq!(kind_of("BACK PANEL.  13 DEGR", &t), "seat_back");
        assert_eq!(kind_of("HEAD PAD. 13 DEGR", &t), "headrest");
        assert_eq!(kind_of("SEAT. 6 DEGREE OFF H", &t), "seat_cushion");
        assert_eq!(kind_of("FLOOR.", &t), "rigid");
        assert_eq!(kind_of("Floor_2", &t), "rigid");
        assert_eq!(kind_of("RIGHT SIDE SEAT/IN.", &t), "rigid");
        assert_eq!(kind_of("Red brick wall", &t), "rigid");
        assert_eq!(kind_of("Luggage bin", &t), "other");
        let mut t2 = Thresholds::default();
        t2.surfaces.insert("bin".into(), "seat_back".into());
        assert_eq!(kind_of("Luggage bin", &t2), "seat_back");
    }
}
