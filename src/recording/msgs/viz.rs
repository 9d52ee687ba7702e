//! What `engage detect` adds to an annotated recording, as standard ROS 2 types that
//! Foxglove and RViz display: `visualization_msgs/msg/MarkerArray` (tracked pedestrians),
//! `std_msgs/msg/Float64MultiArray` (a frame's features, the class scores) and
//! `diagnostic_msgs/msg/DiagnosticArray` (the decision, readable). Definitions are those of
//! ROS 2 Humble's `common_interfaces`, without comments.

use super::{with_deps, CdrError, CdrReader, CdrWriter, Header, RosMessage, HEADER_DEF, TIME_DEF};

const POINT_DEF: (&str, &str) = ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n");
const QUATERNION_DEF: (&str, &str) = (
    "geometry_msgs/Quaternion",
    "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
);
const MARKER_DEF: &str = "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\n\
int32 LINE_STRIP=4\nint32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n\
int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n\
int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n\
std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n\
geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n\
builtin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\n\
std_msgs/ColorRGBA[] colors\nstring texture_resource\nsensor_msgs/CompressedImage texture\n\
UVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\nMeshFile mesh_file\n\
bool mesh_use_embedded_materials\n";

/// `visualization_msgs/msg/Marker` types engage uses.
pub const MARKER_CYLINDER: i32 = 3;
pub const MARKER_TEXT: i32 = 9;
pub const MARKER_DELETEALL: i32 = 3;

/// `visualization_msgs/msg/Marker`, the fields engage fills (textures, meshes, points
/// and per-point colours are written empty).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Marker {
    pub header: Header,
    pub ns: String,
    pub id: i32,
    pub kind: i32,
    pub action: i32,
    pub position: [f64; 3],
    /// x, y, z, w.
    pub orientation: [f64; 4],
    pub scale: [f64; 3],
    /// r, g, b, a in [0, 1].
    pub color: [f32; 4],
    pub lifetime_nanos: i64,
    pub text: String,
}

/// `visualization_msgs/msg/MarkerArray`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MarkerArray {
    pub markers: Vec<Marker>,
}

impl RosMessage for MarkerArray {
    const SCHEMA_NAME: &'static str = "visualization_msgs/msg/MarkerArray";
    fn definition() -> String {
        with_deps(
            "Marker[] markers\n",
            &[
                ("visualization_msgs/Marker", MARKER_DEF),
                (
                    "visualization_msgs/MeshFile",
                    "string filename\nuint8[] data\n",
                ),
                ("visualization_msgs/UVCoordinate", "float32 u\nfloat32 v\n"),
                (
                    "sensor_msgs/CompressedImage",
                    "std_msgs/Header header\nstring format\nuint8[] data\n",
                ),
                ("builtin_interfaces/Duration", "int32 sec\nuint32 nanosec\n"),
                (
                    "std_msgs/ColorRGBA",
                    "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n",
                ),
                ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
                (
                    "geometry_msgs/Pose",
                    "Point position\nQuaternion orientation\n",
                ),
                QUATERNION_DEF,
                POINT_DEF,
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        w.seq_len(self.markers.len());
        for m in &self.markers {
            m.header.write(&mut w);
            w.string(&m.ns);
            w.i32(m.id);
            w.i32(m.kind);
            w.i32(m.action);
            m.position.iter().for_each(|&v| w.f64(v));
            m.orientation.iter().for_each(|&v| w.f64(v));
            m.scale.iter().for_each(|&v| w.f64(v));
            m.color.iter().for_each(|&v| w.f32(v));
            w.i32(m.lifetime_nanos.div_euclid(1_000_000_000) as i32);
            w.u32(m.lifetime_nanos.rem_euclid(1_000_000_000) as u32);
            w.u8(0); // frame_locked
            w.seq_len(0); // points
            w.seq_len(0); // colors
            w.string(""); // texture_resource
            Header::default().write(&mut w); // texture
            w.string("");
            w.bytes(&[]);
            w.seq_len(0); // uv_coordinates
            w.string(&m.text);
            w.string(""); // mesh_resource
            w.string(""); // mesh_file
            w.bytes(&[]);
            w.u8(0); // mesh_use_embedded_materials
        }
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let n = r.seq_len(100_000)?;
        let mut markers = Vec::with_capacity(n);
        for _ in 0..n {
            let header = Header::read(&mut r)?;
            let ns = r.string()?;
            let id = r.i32()?;
            let kind = r.i32()?;
            let action = r.i32()?;
            let mut f = [0.0; 10];
            for v in f.iter_mut() {
                *v = r.f64()?;
            }
            let mut color = [0f32; 4];
            for v in color.iter_mut() {
                *v = r.f32()?;
            }
            let sec = r.i32()? as i64;
            let nsec = r.u32()? as i64;
            r.u8()?;
            let points = r.seq_len(1_000_000)?;
            for _ in 0..points * 3 {
                r.f64()?;
            }
            let colors = r.seq_len(1_000_000)?;
            for _ in 0..colors * 4 {
                r.f32()?;
            }
            r.string()?;
            Header::read(&mut r)?;
            r.string()?;
            r.bytes()?;
            let uvs = r.seq_len(1_000_000)?;
            for _ in 0..uvs * 2 {
                r.f32()?;
            }
            let text = r.string()?;
            r.string()?;
            r.string()?;
            r.bytes()?;
            r.u8()?;
            markers.push(Marker {
                header,
                ns,
                id,
                kind,
                action,
                position: [f[0], f[1], f[2]],
                orientation: [f[3], f[4], f[5], f[6]],
                scale: [f[7], f[8], f[9]],
                color,
                lifetime_nanos: sec * 1_000_000_000 + nsec,
                text,
            });
        }
        Ok(Self { markers })
    }
}

/// `std_msgs/msg/Float64MultiArray` with a one-dimensional layout.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Float64MultiArray {
    /// The dimension's label.
    pub label: String,
    pub data: Vec<f64>,
}

impl RosMessage for Float64MultiArray {
    const SCHEMA_NAME: &'static str = "std_msgs/msg/Float64MultiArray";
    fn definition() -> String {
        with_deps(
            "MultiArrayLayout layout\nfloat64[] data\n",
            &[
                (
                    "std_msgs/MultiArrayLayout",
                    "MultiArrayDimension[] dim\nuint32 data_offset\n",
                ),
                (
                    "std_msgs/MultiArrayDimension",
                    "string label\nuint32 size\nuint32 stride\n",
                ),
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        w.seq_len(1);
        w.string(&self.label);
        w.u32(self.data.len() as u32);
        w.u32(self.data.len() as u32);
        w.u32(0);
        w.seq_len(self.data.len());
        self.data.iter().for_each(|&v| w.f64(v));
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let dims = r.seq_len(64)?;
        let mut label = String::new();
        for d in 0..dims {
            let l = r.string()?;
            r.u32()?;
            r.u32()?;
            if d == 0 {
                label = l;
            }
        }
        r.u32()?;
        let n = r.seq_len(10_000_000)?;
        let data = (0..n).map(|_| r.f64()).collect::<Result<_, _>>()?;
        Ok(Self { label, data })
    }
}

/// `diagnostic_msgs/msg/DiagnosticArray` with one status.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DiagnosticArray {
    pub header: Header,
    /// 0 OK, 1 WARN, 2 ERROR, 3 STALE.
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<(String, String)>,
}

impl RosMessage for DiagnosticArray {
    const SCHEMA_NAME: &'static str = "diagnostic_msgs/msg/DiagnosticArray";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\nDiagnosticStatus[] status\n",
            &[
                (
                    "diagnostic_msgs/DiagnosticStatus",
                    "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\nbyte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values\n",
                ),
                ("diagnostic_msgs/KeyValue", "string key\nstring value\n"),
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.seq_len(1);
        w.u8(self.level);
        w.string(&self.name);
        w.string(&self.message);
        w.string(&self.hardware_id);
        w.seq_len(self.values.len());
        for (k, v) in &self.values {
            w.string(k);
            w.string(v);
        }
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let header = Header::read(&mut r)?;
        let n = r.seq_len(1000)?;
        let mut out = Self {
            header,
            ..Self::default()
        };
        for i in 0..n {
            let level = r.u8()?;
            let name = r.string()?;
            let message = r.string()?;
            let hardware_id = r.string()?;
            let m = r.seq_len(100_000)?;
            let mut values = Vec::with_capacity(m);
            for _ in 0..m {
                values.push((r.string()?, r.string()?));
            }
            if i == 0 {
                out = Self {
                    header: out.header,
                    level,
                    name,
                    message,
                    hardware_id,
                    values,
                };
            }
        }
        Ok(out)
    }
}
