//! The paper's own numbers, transcribed from its tables and text, shown beside the
//! reproduced ones in REPORT.md.

/// (class, precision, recall) rows of one of the paper's result tables.
pub type PrRows = &'static [(&'static str, f64, f64)];

/// Neural network (Weka), 5 classes, telemeter condition (left of the paper's NN table).
pub const MLP_TELEMETER: PrRows = &[
    ("no_one", 0.95, 1.00),
    ("will_interact", 0.91, 0.77),
    ("interact", 0.77, 0.96),
    ("leave_interact", 0.00, 0.00),
    ("someone_around", 0.75, 0.35),
];

/// Neural network (Weka), 5 classes, multimodal condition.
pub const MLP_MULTIMODAL: PrRows = &[
    ("no_one", 0.95, 1.00),
    ("will_interact", 0.90, 0.87),
    ("interact", 0.84, 0.95),
    ("leave_interact", 0.21, 0.01),
    ("someone_around", 0.76, 0.41),
];

/// SVM (scikit-learn), 5 classes, telemeter condition.
pub const SVM_TELEMETER: PrRows = &[
    ("no_one", 0.68, 1.00),
    ("will_interact", 0.80, 0.68),
    ("interact", 0.00, 0.00),
    ("leave_interact", 0.00, 0.00),
    ("someone_around", 0.76, 0.01),
];

/// SVM (scikit-learn), 5 classes, multimodal condition.
pub const SVM_MULTIMODAL: PrRows = &[
    ("no_one", 0.92, 0.88),
    ("will_interact", 0.92, 0.71),
    ("interact", 0.54, 0.77),
    ("leave_interact", 0.04, 0.10),
    ("someone_around", 0.52, 0.29),
];

/// SVM, 3 classes, multimodal condition (second experiment).
pub const SVM_THREE_CLASS: PrRows = &[
    ("will_interact", 0.95, 0.93),
    ("no_one", 0.93, 1.00),
    ("someone_around", 0.99, 0.84),
];

/// The class order of the paper's 5-class tables.
pub const CLASS_ORDER_5: [&str; 5] = [
    "no_one",
    "will_interact",
    "interact",
    "leave_interact",
    "someone_around",
];
/// The class order of the paper's 3-class table.
pub const CLASS_ORDER_3: [&str; 3] = ["will_interact", "no_one", "someone_around"];

/// "The dataset in numbers".
pub const FRAMES: usize = 158_200;
pub const DURATION: &str = "3:30:56";
pub const PARTICIPANTS: usize = 19;
pub const INTERACTIONS: usize = 29;
pub const INTERACTING_PARTICIPANTS: usize = 15;
pub const BOTH_SCENARIOS: usize = 9;
pub const FRAMES_THREE_CLASS: usize = 124_282;
/// Per fold, 5 classes: train, test, let aside.
pub const FOLD_5: (usize, usize, usize) = (140_292, 15_587, 2_321);
/// Per fold, 3 classes: train, test.
pub const FOLD_3: (usize, usize) = (111_854, 12_428);

/// The first seven features of the paper's MRMR ranking (its "7 selected features").
pub const MRMR_TOP7: [&str; 7] = [
    "shoulderPose_rot",
    "cible_dx",
    "cible_y",
    "face_size",
    "face_x",
    "beam",
    "angle",
];

/// What the paper says of its MRMR curve: precision drops at 6 features and is stable from
/// 32 down to 7.
pub const MRMR_CURVE_CLAIM: &str =
    "precision stays pretty stable from 32 features down to 7 and drops at 6; recall behaves the same";

/// What the paper says of its k-means check.
pub const KMEANS_CLAIM: &str = "for k from 2 to 1500 on the 7-feature set, no significant separation of leave_interact and someone_around: their frames are equitably distributed among clusters";

/// What the paper says of MRMR over all 99 features (3 classes).
pub const MRMR99_CLAIM: &str = "the most important feature is the right ankle x position (AnkleRight_x); the facing coefficient and the skeleton distance are selected; MRMR is not efficient on this task";
