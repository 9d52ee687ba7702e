//! The feature catalogue and the label set: the 99 features of the paper's full set, with
//! unit, sensor, native rate and neutral value, loaded from `corpus-schema/features.csv`;
//! the 32-feature multimodal set in the paper's appendix (MRMR) order; the 5-feature
//! telemeter set; the five classes and the 3-class map of the second experiment.

use std::sync::OnceLock;

use serde::Serialize;

/// The paper's frame period, 80 ms: the default period of the frame clock
/// (`sync.frame_period_s`) and the period of the simulator's laser and frame-level truth.
pub const FRAME_PERIOD_NANOS: i64 = 80_000_000;

const FEATURES_CSV: &str = include_str!("../corpus-schema/features.csv");

/// Which part of the paper's feature set a feature belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, PartialOrd, Ord, Hash)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    Pedestrian,
    Skeleton,
    BodyPose,
    Face,
    Acoustic,
}

/// One feature of the catalogue.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Feature {
    /// Column index in the 99-feature full set.
    pub index: usize,
    /// Name as the paper writes it.
    pub name: String,
    pub group: Group,
    pub unit: String,
    /// Sensor channel it is computed from (`laser`, `kinect_skeleton`, `kinect_rgb`, `kinect_audio`).
    pub sensor: String,
    pub rate_hz: f64,
    /// Value carried when the sensor sees nothing.
    pub neutral: f64,
    /// 1-based rank in the paper's 32-feature MRMR table, when in the multimodal set.
    pub multimodal_rank: Option<usize>,
    /// Member of the 5-feature telemeter (spatial) condition.
    pub telemeter: bool,
    pub description: String,
}

/// The whole catalogue.
#[derive(Debug, Clone, Serialize)]
pub struct Catalogue {
    pub features: Vec<Feature>,
}

/// The catalogue compiled into engage.
pub fn catalogue() -> &'static Catalogue {
    static CAT: OnceLock<Catalogue> = OnceLock::new();
    CAT.get_or_init(|| Catalogue::parse(FEATURES_CSV).expect("corpus-schema/features.csv is valid"))
}

/// SHA-256 (hex) of the catalogue compiled into engage (`corpus-schema/features.csv`):
/// tables and models carry it so that features of another catalogue are not mixed up.
pub fn catalogue_hash() -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(FEATURES_CSV.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl Catalogue {
    /// Parses the catalogue CSV; errors name the line.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let mut features = Vec::new();
        for (i, rec) in r.records().enumerate() {
            let line = i + 2;
            let rec = rec.map_err(|e| format!("features.csv:{line}: {e}"))?;
            let f = |k: usize| rec.get(k).unwrap_or("").to_string();
            let group = match f(2).as_str() {
                "pedestrian" => Group::Pedestrian,
                "skeleton" => Group::Skeleton,
                "body_pose" => Group::BodyPose,
                "face" => Group::Face,
                "acoustic" => Group::Acoustic,
                g => return Err(format!("features.csv:{line}: unknown group {g:?}")),
            };
            let num = |k: usize| -> Result<f64, String> {
                f(k).parse().map_err(|_| {
                    format!("features.csv:{line}: column {k} {:?} is not a number", f(k))
                })
            };
            features.push(Feature {
                index: f(0)
                    .parse()
                    .map_err(|_| format!("features.csv:{line}: bad index"))?,
                name: f(1),
                group,
                unit: f(3),
                sensor: f(4),
                rate_hz: num(5)?,
                neutral: num(6)?,
                multimodal_rank: if f(7).is_empty() {
                    None
                } else {
                    Some(num(7)? as usize)
                },
                telemeter: f(8) == "yes",
                description: f(9),
            });
            if features.last().unwrap().index != features.len() - 1 {
                return Err(format!("features.csv:{line}: index out of order"));
            }
        }
        Ok(Self { features })
    }

    /// All 99 names in column order.
    pub fn names(&self) -> Vec<&str> {
        self.features.iter().map(|f| f.name.as_str()).collect()
    }

    /// Index of a feature by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.features.iter().position(|f| f.name == name)
    }

    /// The paper's 32-feature multimodal set, in its appendix (MRMR) order.
    pub fn multimodal(&self) -> Vec<&Feature> {
        let mut v: Vec<&Feature> = self
            .features
            .iter()
            .filter(|f| f.multimodal_rank.is_some())
            .collect();
        v.sort_by_key(|f| f.multimodal_rank);
        v
    }

    /// The telemeter condition: cible_x, cible_y, cible_dx, cible_dy, cible_dist.
    pub fn telemeter(&self) -> Vec<&Feature> {
        self.features.iter().filter(|f| f.telemeter).collect()
    }

    /// Features of a named set: `full` (99), `multimodal` (32), `telemeter` (5).
    pub fn set(&self, name: &str) -> Option<Vec<&Feature>> {
        match name {
            "full" => Some(self.features.iter().collect()),
            "multimodal" => Some(self.multimodal()),
            "telemeter" => Some(self.telemeter()),
            _ => None,
        }
    }
}

/// The five classes of the paper.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum Label {
    WillInteract,
    Interact,
    LeaveInteract,
    NoOne,
    SomeoneAround,
}

impl Label {
    /// In the order of the paper's tables... by class code.
    pub const ALL: [Label; 5] = [
        Label::WillInteract,
        Label::Interact,
        Label::LeaveInteract,
        Label::NoOne,
        Label::SomeoneAround,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            Label::WillInteract => "will_interact",
            Label::Interact => "interact",
            Label::LeaveInteract => "leave_interact",
            Label::NoOne => "no_one",
            Label::SomeoneAround => "someone_around",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.as_str() == s)
    }

    /// The 3-class map of the paper's second experiment: `interact` frames are dropped
    /// (`None`), `leave_interact` becomes `someone_around`.
    pub fn three_class(self) -> Option<Label> {
        match self {
            Label::Interact => None,
            Label::LeaveInteract => Some(Label::SomeoneAround),
            other => Some(other),
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Label::WillInteract => "direct path to the robot before an interaction",
            Label::Interact => "from the first to the last tablet touch of an episode",
            Label::LeaveInteract => "direct path away from the robot after an interaction",
            Label::NoOne => "nobody in the room",
            Label::SomeoneAround => "someone in the room with no interaction under way",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catalogue_has_the_papers_99_features() {
        let c = catalogue();
        assert_eq!(c.features.len(), 99);
        let count = |g| c.features.iter().filter(|f| f.group == g).count();
        assert_eq!(count(Group::Pedestrian), 9);
        assert_eq!(count(Group::Skeleton), 62);
        assert_eq!(count(Group::BodyPose), 20);
        assert_eq!(count(Group::Face), 4);
        assert_eq!(count(Group::Acoustic), 4);
        let mut names = c.names();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 99, "names are unique");
        assert!(c.features.iter().all(|f| f.neutral == 0.0));
    }

    #[test]
    fn multimodal_set_is_the_appendix_table_in_order() {
        // Appendix "Ordered list of 32 most relevant features", transcribed from the paper.
        let paper = [
            "shoulderPose_rot",
            "cible_dx",
            "cible_y",
            "face_size",
            "face_x",
            "beam",
            "angle",
            "hipPose_x",
            "hipPose_y",
            "hipPose_rot",
            "face_y",
            "sad_event",
            "stancePose_rot",
            "torsoPose_rot",
            "shoulderTorque",
            "shoulderPose_y",
            "source_confidence",
            "torsoTorque",
            "stancePose_z",
            "skl_dist",
            "cible_x",
            "hipTorque",
            "torsoPose_y",
            "torsoPose_x",
            "shoulderPose_x",
            "stancePose_x",
            "cible_dy",
            "cible_dist",
            "torsoPose_z",
            "stancePose_y",
            "hipPose_z",
            "shoulderPose_z",
        ];
        let mm: Vec<&str> = catalogue()
            .multimodal()
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        assert_eq!(mm, paper);
        let tele: Vec<&str> = catalogue()
            .telemeter()
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        assert_eq!(
            tele,
            ["cible_x", "cible_y", "cible_dx", "cible_dy", "cible_dist"]
        );
    }

    #[test]
    fn three_class_map() {
        assert_eq!(Label::Interact.three_class(), None);
        assert_eq!(
            Label::LeaveInteract.three_class(),
            Some(Label::SomeoneAround)
        );
        assert_eq!(Label::WillInteract.three_class(), Some(Label::WillInteract));
        for l in Label::ALL {
            assert_eq!(Label::parse(l.as_str()), Some(l));
        }
    }
}
