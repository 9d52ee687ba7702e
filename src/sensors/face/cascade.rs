//! Loading of OpenCV's trained cascades in the "new" XML format (`opencv-cascade-classifier`:
//! `stageType` BOOST, `featureType` HAAR), the format of `haarcascade_frontalface_default.xml`.
//!
//! The numbers are kept at the precision OpenCV keeps them (thresholds, leaves and rectangle
//! weights as `f32`, read through `f64` as OpenCV's `FileStorage` does), and each stage
//! threshold is lowered by OpenCV's `1e-5` so that a window scores exactly as in
//! `CascadeClassifier::detectMultiScale`.

use roxmltree::{Document, Node};

/// The frontal face cascade trained by Rainer Lienhart and shipped by OpenCV (Intel licence
/// in the file's header comment).
pub const FRONTALFACE_DEFAULT_XML: &str = include_str!("haarcascade_frontalface_default.xml");

/// OpenCV subtracts this from every stage threshold when it loads a cascade.
const STAGE_THRESHOLD_EPS: f32 = 1e-5;

/// Why a cascade file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum CascadeError {
    #[error("cascade XML is not well formed: {0}")]
    Xml(#[from] roxmltree::Error),
    #[error("cascade XML line {line}: missing element <{element}>")]
    Missing { line: u32, element: String },
    #[error("cascade XML line {line}: <{element}>: {detail}")]
    Bad {
        line: u32,
        element: String,
        detail: String,
    },
    #[error("cascade {what} is not supported (engage evaluates BOOST cascades of upright HAAR features)")]
    Unsupported { what: String },
}

/// One rectangle of a Haar feature, in window pixels, with its weight.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WeightedRect {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub weight: f32,
}

/// A Haar feature: two or three weighted rectangles (unused ones have weight 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HaarFeature {
    pub rects: [WeightedRect; 3],
}

/// A node of a weak tree: `feature value < threshold` goes `left`, else `right`; a child
/// `<= 0` is the leaf `-child` of the tree, a positive child is a node index in the tree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TreeNode {
    pub feature: usize,
    pub threshold: f32,
    pub left: i32,
    pub right: i32,
}

/// A weak classifier: its nodes (one for a stump) and leaf values.
#[derive(Debug, Clone, PartialEq)]
pub struct WeakTree {
    pub nodes: Vec<TreeNode>,
    pub leaves: Vec<f32>,
}

/// A boosted stage: the window passes when the sum of its trees' leaves is at least
/// `threshold` (already lowered by OpenCV's epsilon).
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub threshold: f32,
    pub trees: Vec<WeakTree>,
}

/// A trained cascade.
#[derive(Debug, Clone, PartialEq)]
pub struct Cascade {
    pub window_width: i32,
    pub window_height: i32,
    pub stages: Vec<Stage>,
    pub features: Vec<HaarFeature>,
}

impl Cascade {
    /// OpenCV's `haarcascade_frontalface_default.xml` (25 stages, 2913 features, 24x24).
    pub fn frontal_face_default() -> &'static Cascade {
        static CELL: std::sync::OnceLock<Cascade> = std::sync::OnceLock::new();
        CELL.get_or_init(|| {
            Cascade::from_xml(FRONTALFACE_DEFAULT_XML).expect("the shipped cascade file parses")
        })
    }

    /// Parses a cascade in OpenCV's new XML format.
    pub fn from_xml(text: &str) -> Result<Cascade, CascadeError> {
        let doc = Document::parse(text)?;
        let root = doc.root_element();
        let cascade = child(&doc, root, "cascade")?;
        let stage_type = text_of(&doc, child(&doc, cascade, "stageType")?);
        if stage_type != "BOOST" {
            return Err(CascadeError::Unsupported {
                what: format!("stageType {stage_type}"),
            });
        }
        let feature_type = text_of(&doc, child(&doc, cascade, "featureType")?);
        if feature_type != "HAAR" {
            return Err(CascadeError::Unsupported {
                what: format!("featureType {feature_type}"),
            });
        }
        let window_width = parse_one::<i32>(&doc, child(&doc, cascade, "width")?)?;
        let window_height = parse_one::<i32>(&doc, child(&doc, cascade, "height")?)?;
        if window_width < 3 || window_height < 3 {
            return Err(bad(
                &doc,
                cascade,
                "window size",
                format!("{window_width}x{window_height}"),
            ));
        }
        let mut features = Vec::new();
        for f in items(child(&doc, cascade, "features")?) {
            let tilted = match f.children().find(|n| n.has_tag_name("tilted")) {
                Some(t) => parse_one::<i32>(&doc, t)? != 0,
                None => false,
            };
            if tilted {
                return Err(CascadeError::Unsupported {
                    what: "tilted Haar features".into(),
                });
            }
            let mut feature = HaarFeature::default();
            let rects: Vec<Node> = items(child(&doc, f, "rects")?).collect();
            if rects.is_empty() || rects.len() > 3 {
                return Err(bad(
                    &doc,
                    f,
                    "rects",
                    format!("{} rectangles (expected 1 to 3)", rects.len()),
                ));
            }
            for (slot, r) in feature.rects.iter_mut().zip(&rects) {
                let v = parse_f64s(&doc, *r)?;
                if v.len() != 5 {
                    return Err(bad(
                        &doc,
                        *r,
                        "rect",
                        format!("{} numbers (expected x y w h weight)", v.len()),
                    ));
                }
                let (x, y, w, h) = (v[0] as i32, v[1] as i32, v[2] as i32, v[3] as i32);
                if x < 0 || y < 0 || w < 0 || h < 0 || x + w > window_width || y + h > window_height
                {
                    return Err(bad(
                        &doc,
                        *r,
                        "rect",
                        format!("{x} {y} {w} {h} outside the window"),
                    ));
                }
                *slot = WeightedRect {
                    x,
                    y,
                    width: w,
                    height: h,
                    weight: v[4] as f32,
                };
            }
            features.push(feature);
        }
        let mut stages = Vec::new();
        for s in items(child(&doc, cascade, "stages")?) {
            let threshold = parse_one::<f64>(&doc, child(&doc, s, "stageThreshold")?)? as f32
                - STAGE_THRESHOLD_EPS;
            let mut trees = Vec::new();
            for w in items(child(&doc, s, "weakClassifiers")?) {
                trees.push(parse_tree(&doc, w, features.len())?);
            }
            if trees.is_empty() {
                return Err(bad(
                    &doc,
                    s,
                    "weakClassifiers",
                    "no weak classifiers".into(),
                ));
            }
            stages.push(Stage { threshold, trees });
        }
        if stages.is_empty() {
            return Err(bad(&doc, cascade, "stages", "no stages".into()));
        }
        Ok(Cascade {
            window_width,
            window_height,
            stages,
            features,
        })
    }

    /// Total number of weak trees over all stages.
    pub fn tree_count(&self) -> usize {
        self.stages.iter().map(|s| s.trees.len()).sum()
    }
}

fn parse_tree(doc: &Document, w: Node, n_features: usize) -> Result<WeakTree, CascadeError> {
    let inodes = child(doc, w, "internalNodes")?;
    let v = parse_f64s(doc, inodes)?;
    if v.is_empty() || v.len() % 4 != 0 {
        return Err(bad(
            doc,
            inodes,
            "internalNodes",
            format!("{} numbers (expected 4 per node)", v.len()),
        ));
    }
    let leaves: Vec<f32> = parse_f64s(doc, child(doc, w, "leafValues")?)?
        .into_iter()
        .map(|x| x as f32)
        .collect();
    let n_nodes = v.len() / 4;
    let mut nodes = Vec::with_capacity(n_nodes);
    for q in v.chunks(4) {
        let node = TreeNode {
            left: q[0] as i32,
            right: q[1] as i32,
            feature: q[2] as usize,
            threshold: q[3] as f32,
        };
        let child_ok = |c: i32| {
            if c > 0 {
                (c as usize) < n_nodes
            } else {
                ((-c) as usize) < leaves.len()
            }
        };
        if q[2] < 0.0 || node.feature >= n_features || !child_ok(node.left) || !child_ok(node.right)
        {
            return Err(bad(
                doc,
                inodes,
                "internalNodes",
                format!("node {q:?} refers outside the tree or features"),
            ));
        }
        nodes.push(node);
    }
    Ok(WeakTree { nodes, leaves })
}

fn line_of(doc: &Document, n: Node) -> u32 {
    doc.text_pos_at(n.range().start).row
}

fn bad(doc: &Document, n: Node, element: &str, detail: String) -> CascadeError {
    CascadeError::Bad {
        line: line_of(doc, n),
        element: element.into(),
        detail,
    }
}

fn child<'a, 'i>(doc: &Document, n: Node<'a, 'i>, tag: &str) -> Result<Node<'a, 'i>, CascadeError> {
    n.children()
        .find(|c| c.has_tag_name(tag))
        .ok_or_else(|| CascadeError::Missing {
            line: line_of(doc, n),
            element: tag.into(),
        })
}

/// The `<_>` entries of a sequence element.
fn items<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children()
        .filter(|c| c.is_element() && c.has_tag_name("_"))
}

fn text_of(_doc: &Document, n: Node) -> String {
    n.children()
        .filter_map(|c| c.text())
        .collect::<String>()
        .trim()
        .to_string()
}

fn parse_one<T: std::str::FromStr>(doc: &Document, n: Node) -> Result<T, CascadeError> {
    let t = text_of(doc, n);
    t.parse::<T>().map_err(|_| {
        bad(
            doc,
            n,
            n.tag_name().name(),
            format!("cannot read number {t:?}"),
        )
    })
}

fn parse_f64s(doc: &Document, n: Node) -> Result<Vec<f64>, CascadeError> {
    text_of(doc, n)
        .split_ascii_whitespace()
        .map(|t| {
            t.parse::<f64>().map_err(|_| {
                bad(
                    doc,
                    n,
                    n.tag_name().name(),
                    format!("cannot read number {t:?}"),
                )
            })
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // values as the cascade file writes them
mod tests {
    use super::*;

    #[test]
    fn shipped_cascade_has_opencv_shape() {
        let c = Cascade::frontal_face_default();
        assert_eq!((c.window_width, c.window_height), (24, 24));
        assert_eq!(c.stages.len(), 25);
        assert_eq!(c.features.len(), 2913);
        assert_eq!(c.tree_count(), 2913);
        assert_eq!(c.stages[0].trees.len(), 9);
        // First stage threshold -5.0425500869750977 lowered by 1e-5, at f32.
        assert_eq!(
            c.stages[0].threshold,
            (-5.042_550_086_975_097_7_f64 as f32) - 1e-5
        );
        let t = &c.stages[0].trees[0];
        assert_eq!(
            t.nodes[0],
            TreeNode {
                feature: 0,
                threshold: -3.151_199_966_669_082_6e-2_f64 as f32,
                left: 0,
                right: -1
            }
        );
        assert_eq!(
            t.leaves,
            vec![
                2.087_538_003_921_508_8_f64 as f32,
                -2.217_210_054_397_583_f64 as f32
            ]
        );
        let f0 = c.features[0];
        assert_eq!(
            f0.rects[0],
            WeightedRect {
                x: 6,
                y: 4,
                width: 12,
                height: 9,
                weight: -1.0
            }
        );
        assert_eq!(
            f0.rects[1],
            WeightedRect {
                x: 6,
                y: 7,
                width: 12,
                height: 3,
                weight: 3.0
            }
        );
        assert_eq!(f0.rects[2].weight, 0.0);
        assert!(FRONTALFACE_DEFAULT_XML.contains("Intel License Agreement"));
    }

    #[test]
    fn bad_cascades_name_the_problem() {
        let lbp = "<opencv_storage><cascade><stageType>BOOST</stageType><featureType>LBP</featureType></cascade></opencv_storage>";
        assert!(matches!(
            Cascade::from_xml(lbp),
            Err(CascadeError::Unsupported { .. })
        ));
        let missing = "<opencv_storage><cascade><stageType>BOOST</stageType><featureType>HAAR</featureType>\n<width>24</width></cascade></opencv_storage>";
        match Cascade::from_xml(missing) {
            Err(CascadeError::Missing { element, .. }) => assert_eq!(element, "height"),
            other => panic!("{other:?}"),
        }
        let outside = "<opencv_storage><cascade><stageType>BOOST</stageType><featureType>HAAR</featureType>
<width>4</width><height>4</height><stages><_><stageThreshold>0</stageThreshold><weakClassifiers><_>
<internalNodes>0 -1 0 0.5</internalNodes><leafValues>1 -1</leafValues></_></weakClassifiers></_></stages>
<features><_><rects><_>0 0 5 1 1.</_></rects></_></features></cascade></opencv_storage>";
        match Cascade::from_xml(outside) {
            Err(CascadeError::Bad { line, element, .. }) => {
                assert_eq!((line, element.as_str()), (4, "rect"))
            }
            other => panic!("{other:?}"),
        }
    }
}
