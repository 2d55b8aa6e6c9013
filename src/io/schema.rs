//! The types of `report.json` (`docs/report.md`): [`Report`] and everything in it, public,
//! with serde `Serialize` and `Deserialize`. `report.json` is the serialization of a
//! [`Report`] ([`super::report::report`] builds it), so a Rust program reads a report back
//! with [`Report::from_json`] instead of a hand-made parser.
//!
//! Exact numbers are strings (`"p/q"`, surds as `"a+b*sqrt(d)"`); `f64` fields are their nearest
//! doubles, for display. JSON has no infinity: an exact value beyond the range of `f64`
//! (possible with exponents in the scene file) is written `null`, and such a report does not
//! read back (a typed error); its exact strings are always there.
//!
//! Objects whose `"kind"` (or, for shadow edges, `"source"`) names the variant are enums here;
//! every object refuses unknown fields, so a report of another layout is an error, not a
//! silently partial value.
//!
//! ```
//! use penumbra::io::schema::{FaceLightEntry, Report};
//! use penumbra::kernel::Point3;
//! use penumbra::scene::{Light, Scene};
//! use penumbra::shadow::{scene_shadows, Options};
//! let p = |x, y, z| Point3::from_i64(x, y, z);
//! let mut b = Scene::builder();
//! b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
//!     .add_box(p(0, 0, 1), p(1, 1, 2))
//!     .add_light(Light::Point(p(0, 0, 6)));
//! let scene = b.build().unwrap();
//! let s = scene_shadows(&scene, &Options::default()).unwrap();
//! let text = penumbra::io::report::report(&scene, &s, false).to_json();
//! let back = Report::from_json(&text).unwrap();
//! let floor = &back.receivers[0];
//! // the box's shadow splits the floor: some face does not see the light
//! assert!(floor.faces.iter().any(|f| matches!(f.lights[0], FaceLightEntry::Point { seen: false, .. })));
//! assert_eq!(back.to_json(), text);
//! ```

use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::{Map, Value};
use std::collections::BTreeMap;
use std::fmt;

pub use crate::kernel::ConicKind;
pub use crate::visibility::CriticalStats;

/// An exact number as a string: `"p/q"` (or an integer), or a surd `"a+b*sqrt(d)"`.
pub type Exact = String;
/// An exact point.
pub type ExactPoint = [Exact; 3];
/// A point rounded to doubles.
pub type F64Point = [f64; 3];

/// The version of the report's layout (`docs/report.md`): 7 since area edges' `"face_plane"`
/// events (a polygon seen edge-on); 6 since lights at infinity
/// (`"distant"` and `"distant_area"` light entries, an area entry's `pole`); 5 since area lights' EEE events
/// (`"lines"` events, conic area edges, the light entry's `eee`); 4 since area lights (their light
/// entries, shadow edges with `"source": "area"`, and faces' `"kind": "area"` entries); 3 since
/// every face's entry for a light carries its `irradiance`; 2 when one arrangement per receiver came to hold every
/// light's edges and every face to list every light (1: separate `linear_arrangement` and
/// `linear_faces`, without this field).
pub const SCHEMA_VERSION: u32 = 7;

/// Why a report could not be read.
#[derive(Debug)]
pub enum ReportError {
    /// Not JSON, or not the layout of [`Report`] (a missing or unknown field, a wrong type).
    Json(serde_json::Error),
    /// A report of another layout version.
    Version {
        /// The version in the file.
        found: u64,
        /// The version this build reads ([`SCHEMA_VERSION`]).
        expected: u32,
    },
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Json(e) => write!(f, "not a penumbra report: {e}"),
            ReportError::Version { found, expected } => write!(
                f,
                "report schema_version {found}, but this build reads version {expected}"
            ),
        }
    }
}

impl std::error::Error for ReportError {}

/// A whole `report.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Report {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The version of penumbra that wrote it.
    pub penumbra: String,
    /// The scene's sizes.
    pub scene: SceneCounts,
    /// Every light, in scene order.
    pub lights: Vec<LightEntry>,
    /// One per polygon of the scene, in scene order.
    pub receivers: Vec<Receiver>,
    /// Upper bound on the distance of any f64 point (or curved face polyline) from the exact
    /// geometry.
    pub boundary_tolerance: f64,
    /// Counts of what was computed.
    pub stats: RunStats,
}

impl Report {
    /// The report as `report.json` writes it (pretty-printed, a final newline).
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a report serializes");
        s.push('\n');
        s
    }

    /// Reads a report, checking its layout version first.
    pub fn from_json(text: &str) -> Result<Report, ReportError> {
        let v: Value = serde_json::from_str(text).map_err(ReportError::Json)?;
        let found = v.get("schema_version").and_then(Value::as_u64);
        match found {
            Some(n) if n == u64::from(SCHEMA_VERSION) => {}
            Some(n) => {
                return Err(ReportError::Version {
                    found: n,
                    expected: SCHEMA_VERSION,
                })
            }
            // no version: the layout error says what is missing
            None => {}
        }
        serde_json::from_value(v).map_err(ReportError::Json)
    }
}

/// `scene`: the scene's sizes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneCounts {
    /// Solids (boxes, laminas, meshes).
    pub solids: usize,
    /// Polygons of all solids.
    pub polygons: usize,
    /// Lights.
    pub lights: usize,
}

/// A solid's vertex: `{"solid", "vertex"}` (solid-local index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VertexRef {
    /// The solid.
    pub solid: usize,
    /// The vertex, solid-local.
    pub vertex: usize,
}

/// A scene edge: `{"solid", "vertices": [a, b]}` (solid-local indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeRef {
    /// The solid.
    pub solid: usize,
    /// Its two vertices, solid-local.
    pub vertices: [usize; 2],
}

/// A polygon: `{"solid", "face"}`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonRef {
    /// The solid.
    pub solid: usize,
    /// The face of the solid.
    pub face: usize,
}

/// A vertex of a visibility map, by what defines it: `{"real": vertex}` (a scene vertex seen
/// from the light) or `{"apparent": [edges]}` (the crossing of the edges' projections).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MapVertex {
    /// A scene vertex.
    Real(VertexRef),
    /// The crossing of these edges.
    Apparent(Vec<EdgeRef>),
}

/// An exact value and its nearest double: `{"exact", "f64"}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExactValue {
    /// Exact (a rational or a surd).
    pub exact: Exact,
    /// Rounded.
    pub f64: f64,
}

/// Two points, exact and rounded: `{"exact": [p, q], "f64": [p, q]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Endpoints {
    /// Exact coordinates (rationals, or surds of one field per point).
    pub exact: [ExactPoint; 2],
    /// Rounded.
    pub f64: [F64Point; 2],
}

/// An entry of `lights`, by `"kind"`.
#[derive(Clone, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // a value read or written once, not stored in bulk
pub enum LightEntry {
    /// `"point"`.
    Point(PointLightEntry),
    /// `"linear"`.
    Linear(LinearLightEntry),
    /// `"area"`.
    Area(AreaLightEntry),
    /// `"distant"`: a point light at infinity.
    Distant(DistantLightEntry),
    /// `"distant_area"`: a polygon of directions at infinity (`vertices` are its directions,
    /// `pole` names its chart).
    DistantArea(AreaLightEntry),
}

impl LightEntry {
    /// The light's index in the scene.
    pub fn light(&self) -> usize {
        match self {
            LightEntry::Point(l) => l.light,
            LightEntry::Linear(l) => l.light,
            LightEntry::Area(l) | LightEntry::DistantArea(l) => l.light,
            LightEntry::Distant(l) => l.light,
        }
    }
}

/// A point light at infinity: its direction and its visibility map's sizes (the map of its
/// exact frame, `scene::DistantFrame`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistantLightEntry {
    /// Index in the scene's lights.
    pub light: usize,
    /// The direction towards it, exact.
    pub direction: ExactPoint,
    /// Its visibility map.
    pub visibility_map: MapCounts,
}

/// An area light: its polygon and what its meshes took.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaLightEntry {
    /// Index in the scene's lights.
    pub light: usize,
    /// Its vertices, rounded (counter-clockwise about the side it lights); for a distant
    /// area light its directions as the scene gives them (rounded; exact in the scene).
    pub vertices: Vec<F64Point>,
    /// For a distant area light, the pole `h` of its chart of directions (the plane
    /// `h·d = 1`, where its visible regions and fractions are measured: `scene::DistantFrame`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pole: Option<ExactPoint>,
    /// Receivers it can reach (a mesh computed on each).
    pub receivers: usize,
    /// Candidate segments inserted, over those receivers.
    pub candidates: usize,
    /// Candidate edges dropped (the same view on both sides).
    pub dropped_edges: usize,
    /// Its shadow edges kept, over all receivers.
    pub shadow_edges: usize,
    /// Those edges by the paper's three sets (each edge in the first set one of its events
    /// belongs to, in this order), and the edges of neither.
    pub sets: AreaSetCounts,
    /// The EEE events (three lines seen through one point: conic shadow edges), summed over
    /// the receivers.
    pub eee: EeeEntry,
    /// Whether every EEE event was computed (`false` only when an arc could not be made an
    /// exact curve or a curve arrangement failed: then the mesh may miss conic edges).
    pub conic_events_computed: bool,
}

/// What an area light's meshes did about EEE events (`shadow::EeeCounts`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EeeEntry {
    /// Triples of pairwise skew lines (at most one fixed in the light's plane) examined.
    pub triples: usize,
    /// Four-line stabbers found (a fourth line cutting a triple's conic).
    pub stabbers: usize,
    /// Candidate arcs inserted.
    pub arcs: usize,
    /// Arcs kept as shadow edges.
    pub kept: usize,
    /// Kept arcs with the same view on both sides along part of them.
    pub partly_kept: usize,
    /// Arcs that could not be made exact curves, and failed curve arrangements.
    pub failures: usize,
}

/// A point light: its position and its visibility map's sizes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLightEntry {
    /// Index in the scene's lights.
    pub light: usize,
    /// Rounded.
    pub position: F64Point,
    /// Its visibility map.
    pub visibility_map: MapCounts,
}

/// A point light's visibility map, counted (glued over the sphere: `V − E + F = 1 + C`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapCounts {
    /// Vertices.
    pub vertices: usize,
    /// Of which scene vertices.
    pub real_vertices: usize,
    /// Of which crossings of edges.
    pub apparent_vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces.
    pub faces: usize,
    /// Connected components.
    pub components: usize,
    /// Polygons facing the light.
    pub front_polygons: usize,
    /// The frame of the sector charts.
    pub frame: usize,
    /// Edges of the six sector arrangements.
    pub sector_arrangement_edges: usize,
}

/// A linear light: its ends, critical points and counts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearLightEntry {
    /// Index in the scene's lights.
    pub light: usize,
    /// `a` and `b`: `L(t) = a + t (b − a)`.
    pub ends: Endpoints,
    /// Sorted by `t`.
    pub critical_points: Vec<CriticalEntry>,
    /// Between consecutive distinct critical points.
    pub intervals: usize,
    /// Its shadow edges, by source.
    pub shadow_edges: LinearEdgeCounts,
    /// Where the light runs onto a polygon in its plane.
    pub touch_points: usize,
    /// Where the light crosses a receiver's plane.
    pub crossings: usize,
    /// Maps after the search.
    pub maps: MapUse,
    /// The critical-point sweep's counts.
    pub search: CriticalStats,
    /// Map vertices that cast no traced edge.
    pub skipped: SkippedCounts,
}

/// A linear light's shadow edges, by source.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct LinearEdgeCounts {
    pub endpoint: usize,
    pub traced: usize,
    pub conics: usize,
    pub planar: usize,
    pub closing: usize,
    pub touch: usize,
    pub contact: usize,
}

/// Maps built after the search, or reused from the sweep at the same `t`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct MapUse {
    pub built: usize,
    pub reused: usize,
}

/// Map vertices that cast no traced edge (`shadow::LinearStats`; `docs/report.md`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct SkippedCounts {
    pub degenerate_vertices: usize,
    pub on_receiver_boundary: usize,
    pub contacts: usize,
    pub on_light_line: usize,
    pub straight_contours: usize,
}

/// What makes a critical point, by `"kind"`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CriticalKindEntry {
    /// `"ev"`: the light meets the plane of a vertex and an edge.
    Ev {
        /// The vertex.
        vertex: VertexRef,
        /// The edge.
        edge: EdgeRef,
    },
    /// `"eee"`: a line through the light and three edges.
    Eee {
        /// The three edges.
        edges: Vec<EdgeRef>,
    },
    /// `"face"`: the light crosses a polygon's plane.
    Face {
        /// The polygon.
        polygon: PolygonRef,
    },
}

/// A critical point of a linear light: its kind's fields, `"t"` and `"changes_map"`.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalEntry {
    /// What makes it.
    pub kind: CriticalKindEntry,
    /// Its parameter on the light.
    pub t: ExactValue,
    /// Whether the visibility map changes there.
    pub changes_map: bool,
}

/// A receiving polygon: its shadow edges, its one arrangement and the faces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Receiver {
    /// The solid.
    pub solid: usize,
    /// The face of the solid.
    pub face: usize,
    /// Outward, unit.
    pub normal: F64Point,
    /// Its vertices.
    pub polygon: Vec<F64Point>,
    /// Every light's shadow edges on it.
    pub shadow_edges: Vec<ShadowEdgeEntry>,
    /// Counts of its one arrangement.
    pub arrangement: ArrangementCounts,
    /// The bounded faces: they cover the polygon exactly.
    pub faces: Vec<FaceEntry>,
}

/// A segment or a conic arc.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeShape {
    /// Straight.
    Segment,
    /// An arc of a conic.
    Conic,
}

/// A shadow edge on a receiver, by `"source"`.
#[derive(Clone, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // boxing would only make matching on it clumsier
pub enum ShadowEdgeEntry {
    /// In the point-light format: a point light's edge (no `source`), or a linear light's
    /// endpoint, planar or touch edge.
    Cast(CastEdge),
    /// `"source": "traced"`: drawn by a map vertex while the eye moves along a linear light.
    Traced(TracedEdge),
    /// `"source": "contact"`: a scene edge lying on the receiver.
    Contact(ContactEdge),
    /// `"source": "area"`: an area light's edge, with what generates it.
    Area(AreaEdgeEntry),
}

/// An area light's shadow edges by set (`docs/report.md`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaSetCounts {
    /// Cast from a light vertex (VE with a light vertex: the point-light edges of the vertices).
    pub vertices: usize,
    /// Cast from a light edge (EV with a light edge: the linear-light edges of the boundary).
    pub boundary: usize,
    /// Critical curves inside the light (a scene vertex aligned with a scene edge, a section
    /// or another fixed point of the light's plane).
    pub interior: usize,
    /// Scene edges lying on the receiver.
    pub contact: usize,
    /// The light's plane crossing the receiver.
    pub light_plane: usize,
}

/// An area light's shadow edge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaEdgeEntry {
    /// Always a segment (so far).
    pub kind: EdgeShape,
    /// The light.
    pub light: usize,
    /// Every event whose critical surface holds it.
    pub events: Vec<AreaEventEntry>,
    /// Its ends.
    pub endpoints: Endpoints,
}

/// What generates an area light's shadow edge (`shadow::AreaEvent`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AreaEventEntry {
    /// A fixed point of the light's plane seen on an occluder edge.
    PointEdge {
        /// The point.
        point: FixedPointEntry,
        /// The edge.
        edge: EdgeRef,
    },
    /// A scene vertex seen on a fixed segment.
    VertexSegment {
        /// The vertex.
        vertex: VertexRef,
        /// The segment.
        segment: FixedSegmentEntry,
    },
    /// A scene vertex seen on a scene edge.
    VertexEdge {
        /// The vertex.
        vertex: VertexRef,
        /// The edge.
        edge: EdgeRef,
    },
    /// Three lines seen through one point (EEE), sorted.
    Lines([AreaLineEntry; 3]),
    /// A polygon seen edge-on (its plane).
    FacePlane(PolygonRef),
    /// A scene edge lying on the receiver.
    Contact(EdgeRef),
    /// The light's plane crossing the receiver.
    LightPlane,
}

/// One line of an EEE event (`shadow::AreaLine`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AreaLineEntry {
    /// A light edge or a polygon's section in the light's plane.
    Segment(FixedSegmentEntry),
    /// A scene edge.
    Edge(EdgeRef),
}

/// A fixed point of an area light's plane (`shadow::FixedPoint`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FixedPointEntry {
    /// A vertex of the light.
    LightVertex(usize),
    /// A scene vertex in the light's plane.
    SceneVertex(VertexRef),
    /// Where a scene edge crosses the light's plane.
    Crossing(EdgeRef),
    /// Where two fixed segments meet.
    Meet([FixedSegmentEntry; 2]),
    /// Where a fixed segment crosses the receiver's plane.
    OnReceiverPlane(FixedSegmentEntry),
}

/// A fixed segment of an area light's plane (`shadow::FixedSegment`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FixedSegmentEntry {
    /// Edge `k` of the light.
    LightEdge(usize),
    /// A piece of a polygon's section by the light's plane.
    Section {
        /// The polygon.
        polygon: PolygonRef,
        /// Which piece along the section.
        piece: usize,
    },
    /// The receiver's plane's trace on the light's plane (beyond it the light is behind the
    /// receiver).
    ReceiverPlane,
}

/// A shadow edge in the point-light format.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CastEdge {
    /// Always a segment.
    pub kind: EdgeShape,
    /// The light.
    pub light: usize,
    /// The nearer polygon whose boundary casts it.
    pub occluder: PolygonRef,
    /// The scene edges casting it.
    pub casting_edges: Vec<EdgeRef>,
    /// `λ1`, `λ2`: at each end, the map vertex and another map edge there.
    pub delimiters: [Delimiter; 2],
    /// Its ends.
    pub endpoints: Endpoints,
    /// For a linear light's edge: where it comes from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<CastSource>,
}

/// A delimiter of a point-light shadow edge: the map vertex and `lambda`, another map edge
/// there (the paper's `getOtherEdge`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Delimiter {
    /// The map vertex.
    pub vertex: MapVertex,
    /// The other edge, when there is one.
    pub lambda: Option<EdgeRef>,
}

/// Where a linear light's edge in the point-light format comes from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum CastSource {
    /// `{"endpoint": k}`: an edge of the end `a` (0) or `b` (1).
    Endpoint(usize),
    /// `{"planar": {"t", "partner"}}`: cast at a planar critical point.
    Planar {
        /// The critical point.
        t: Exact,
        /// The edge sharing the plane with the casting edge.
        partner: EdgeRef,
    },
    /// `{"touch": {"t", "side"}}`: cast at a touch point, from side `side`.
    Touch {
        /// The touch point.
        t: Exact,
        /// 0: the light before `t`, 1: after it.
        side: usize,
    },
}

/// A traced shadow edge of a linear light (`"source": "traced"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TracedEdge {
    /// A segment, or a conic arc (then `conic` is set).
    pub kind: EdgeShape,
    /// The light.
    pub light: usize,
    /// The map vertex that traces it.
    pub generator: MapVertex,
    /// The light's parameters it is traced over.
    pub interval: [ExactValue; 2],
    /// What ends it at each end.
    pub ends: [TraceEndEntry; 2],
    /// Its ends, in `Q` or `Q(√D)`.
    pub endpoints: Endpoints,
    /// A point strictly inside.
    pub through: Through,
    /// The conic, for an arc.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub conic: Option<ConicEntry>,
}

/// What ends a traced edge: a critical point, or an end of the light.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TraceEndEntry {
    /// `{"critical": [kinds]}`.
    Critical(Vec<CriticalKindEntry>),
    /// `{"light_end": k, "events": [kinds exactly at the end]}`.
    LightEnd {
        /// 0 for `a`, 1 for `b`.
        light_end: usize,
        /// Critical points exactly at that end.
        events: Vec<CriticalKindEntry>,
    },
}

/// A point strictly inside a traced edge, traced from `L(t)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Through {
    /// A rational parameter.
    pub t: Exact,
    /// Exact.
    pub exact: ExactPoint,
    /// Rounded.
    pub f64: F64Point,
}

/// The conic of a traced arc: `x = origin + u·e1 + v·e2` with `A u² + B uv + C v² + D u + E v
/// + F = 0`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConicEntry {
    /// Its class.
    pub class: ConicKind,
    /// The frame of the receiver's plane.
    pub frame: Frame,
    /// `A, B, C, D, E, F`, exact.
    pub coefficients: [Exact; 6],
}

/// An exact frame of a plane.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Frame {
    pub origin: ExactPoint,
    pub e1: ExactPoint,
    pub e2: ExactPoint,
}

/// A scene edge lying on the receiver, cut to what the light sees (`"source": "contact"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactEdge {
    /// Always a segment.
    pub kind: EdgeShape,
    /// The light.
    pub light: usize,
    /// The scene edge on the receiver.
    pub edge: EdgeRef,
    /// The polygons it bounds, seen.
    pub occluders: Vec<PolygonRef>,
    /// `μ` along the edge at each end.
    pub range: [ExactValue; 2],
    /// What ends it.
    pub ends: [ContactEnd; 2],
    /// Its ends.
    pub endpoints: Endpoints,
}

/// An end of a contact edge: the map vertex seen there from `L(t)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactEnd {
    /// The map vertex.
    pub vertex: MapVertex,
    /// A critical point or an end of the light.
    pub t: ExactValue,
}

/// How a receiver's arrangement was decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DecidedIn {
    /// The segment fast path (`arrangement::Arrangement`).
    #[serde(rename = "coordinates")]
    Coordinates,
    /// In the curves' parameters (`arrangement::CurveFaces`).
    #[serde(rename = "curve parameters")]
    CurveParameters,
}

/// Counts of a receiver's one arrangement.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArrangementCounts {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces, the unbounded one counted.
    pub faces: usize,
    /// The most shadow edges merged into one arrangement edge.
    pub max_multiplicity: usize,
    /// Vertices by degree.
    pub vertex_degrees: BTreeMap<usize, usize>,
    /// Arrangement edges covered twice or more.
    pub overlapping_edges: usize,
    /// Linear and area lights' edges on conic arcs.
    pub conic_edges: usize,
    /// Straight linear and area lights' edges with an end in `Q(√D)`.
    pub irrational_endpoint_edges: usize,
    /// Coordinates or curve parameters.
    pub decided_in: DecidedIn,
    /// Why the linear lights' edges could not be arranged (not produced by the pipeline).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
}

/// A bounded face of a receiver's arrangement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaceEntry {
    /// Its outer boundary, rounded points of the polygon's plane (`null` if a curved boundary
    /// could not be drawn).
    pub outer: Option<Vec<F64Point>>,
    /// Its holes.
    pub holes: Option<Vec<Vec<F64Point>>>,
    /// Exact, strictly inside the face.
    pub sample_point: ExactPoint,
    /// The lights of which it sees any part.
    pub lights_seen: Vec<usize>,
    /// What it sees of every light, in scene order.
    pub lights: Vec<FaceLightEntry>,
}

/// What a face sees of one light, by `"kind"`, and the irradiance it gets from it at its
/// sample point.
#[derive(Clone, Debug, PartialEq)]
pub enum FaceLightEntry {
    /// `"point"`.
    Point {
        /// The light.
        light: usize,
        /// Seen from the face's interior.
        seen: bool,
        /// At the sample point (intensity 1).
        irradiance: IrradianceEntry,
    },
    /// `"linear"`.
    Linear {
        /// The light.
        light: usize,
        /// The visible parts, in increasing parameter.
        parts: Vec<PartEntry>,
        /// At the sample point (intensity 1 per unit length).
        irradiance: IrradianceEntry,
    },
    /// `"area"`.
    Area {
        /// The light.
        light: usize,
        /// The visible area over the light's, exact.
        visible_fraction: Exact,
        /// The visible region (empty in the umbra).
        visible: Vec<VisibleEntry>,
        /// At the sample point (Lambertian, radiance 1).
        irradiance: IrradianceEntry,
    },
}

/// A visible region of an area light: exact rings (outer counter-clockwise about the light's
/// normal, holes clockwise) and, ring by ring, what delimits each edge (`delimiters[0]` the
/// outer ring's, then each hole's; edge `i` runs from point `i` to point `i + 1`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisibleEntry {
    /// The outer ring.
    pub outer: Vec<ExactPoint>,
    /// The holes.
    pub holes: Vec<Vec<ExactPoint>>,
    /// Per ring, per edge.
    pub delimiters: Vec<Vec<AreaDelimiterEntry>>,
}

/// What delimits an edge of an area light's visible region.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AreaDelimiterEntry {
    /// `{"light_edge": k}`: edge `k` of the light.
    LightEdge(usize),
    /// `{"edges": [...]}`: occluder edges whose shadow runs along it.
    Edges(Vec<EdgeRef>),
    /// `{"plane": polygon}`: the polygon's plane meets the light's there.
    Plane(PolygonRef),
}

/// An irradiance: the exact value lies within `error` of `f64` (`shadow::irradiance`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrradianceEntry {
    /// The value, rounded.
    pub f64: f64,
    /// A proven bound on the distance to the exact value.
    pub error: f64,
}

impl FaceLightEntry {
    /// The light's index in the scene.
    pub fn light(&self) -> usize {
        match self {
            FaceLightEntry::Point { light, .. }
            | FaceLightEntry::Linear { light, .. }
            | FaceLightEntry::Area { light, .. } => *light,
        }
    }
}

/// A visible part of a linear light.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartEntry {
    /// From and to, exact.
    pub t: [Exact; 2],
    /// Rounded.
    pub f64: [f64; 2],
    /// What delimits it at each end.
    pub delimiters: [LightDelimiterEntry; 2],
}

/// What delimits a visible part of a linear light.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum LightDelimiterEntry {
    /// `{"end": k}`: an end of the light.
    End(usize),
    /// `{"edges": [...]}`: occluder edges grazed there.
    Edges(Vec<EdgeRef>),
    /// `{"plane": polygon}`: the light crosses the polygon's plane there.
    Plane(PolygonRef),
}

/// `stats`: what was computed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunStats {
    /// The arithmetic mode's name.
    pub arithmetic: String,
    /// Decisions and constructions made.
    pub predicates: PredicateStats,
    /// Each point light's map sizes.
    pub visibility_maps: Vec<MapSize>,
    /// Point lights' shadow edges.
    pub shadow_edges: usize,
    /// Receivers with point-light edges.
    pub receivers_with_shadow_edges: usize,
    /// Endpoint pairs with equal signature, checked to coincide.
    pub matched_endpoints: usize,
    /// Vertices of all receivers' arrangements by degree.
    pub arrangement_vertex_degrees: BTreeMap<usize, usize>,
    /// Linear lights' shadow edges.
    pub linear_light_shadow_edges: usize,
    /// Critical points over all linear lights, by kind.
    pub critical_points: CriticalCounts,
    /// Receivers by arrangement path.
    pub arrangements: PathCounts,
    /// Four-line problems solved.
    pub stabbers: usize,
    /// Conic arcs traced.
    pub conics: usize,
    /// Degenerate configurations met.
    pub degeneracies: Degeneracies,
    /// Wall-clock times (with `--timings` only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_ms: Option<TimeMs>,
}

/// Decisions by predicate and constructions by kind (`num::filter::Stats`).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PredicateStats {
    /// By predicate name.
    pub predicates: BTreeMap<String, PredicateCount>,
    /// By construction name.
    pub constructions: BTreeMap<String, u64>,
}

impl From<&crate::num::filter::Stats> for PredicateStats {
    fn from(s: &crate::num::filter::Stats) -> Self {
        use crate::num::filter::{Construction, Pred};
        PredicateStats {
            predicates: Pred::ALL
                .iter()
                .map(|&p| {
                    let u = s.unchecked(p);
                    let c = PredicateCount {
                        filtered: s.filtered(p),
                        exact: s.exact(p),
                        unchecked: (u > 0).then_some(u),
                    };
                    (p.name().to_string(), c)
                })
                .collect(),
            constructions: Construction::ALL
                .iter()
                .map(|&c| (c.name().to_string(), s.built(c)))
                .collect(),
        }
    }
}

/// One predicate's decisions.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PredicateCount {
    /// Decided by the floating-point filter.
    pub filtered: u64,
    /// Decided exactly (the filter's fallback, or exact mode).
    pub exact: u64,
    /// Decided in plain f64, unchecked (mode f64).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unchecked: Option<u64>,
}

/// A point light's map sizes, as in `lights`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct MapSize {
    pub light: usize,
    pub vertices: usize,
    pub edges: usize,
    pub faces: usize,
}

/// Critical points by kind.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct CriticalCounts {
    pub ev: usize,
    pub eee: usize,
    pub face: usize,
}

/// Receivers by arrangement path.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathCounts {
    /// Decided in coordinates.
    pub segments: usize,
    /// Decided in curve parameters.
    pub curves: usize,
    /// With a failure.
    pub failed: usize,
}

/// Degenerate configurations met.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Degeneracies {
    /// The light in the polygon's plane (per point light and polygon).
    pub polygons_edge_on_to_a_light: usize,
    /// Coplanar polygons seen at equal depth.
    pub map_faces_with_coplanar_ties: usize,
    /// Concurrent projected edges.
    pub map_vertices_of_three_or_more_edges: usize,
    /// Shadow edges cast by several edges at once.
    pub shadow_edges_with_several_casting_edges: usize,
}

/// Wall-clock times in milliseconds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct TimeMs {
    pub visibility_maps: f64,
    pub shadow_edges: f64,
    pub arrangements: f64,
    pub linear_lights: f64,
    pub area_lights: f64,
}

// ---------------------------------------------------------------------------------------------
// Objects named by a field inside them ("kind", "source"). serde's internally tagged enums
// buffer their content, which loses numbers under serde_json's `arbitrary_precision` (the
// scene reader needs it: decimals read exactly); these go through a `Value` instead.

/// `inner`'s fields with `extra` fields after them.
fn with_fields<S: Serializer, T: Serialize>(
    s: S,
    front: &[(&str, Value)],
    inner: &T,
    back: &[(&str, Value)],
) -> Result<S::Ok, S::Error> {
    use serde::ser::Error as _;
    let v = serde_json::to_value(inner).map_err(S::Error::custom)?;
    let Value::Object(fields) = v else {
        return Err(S::Error::custom("an object"));
    };
    let mut m = Map::new();
    for (k, x) in front {
        m.insert((*k).to_string(), x.clone());
    }
    // a field of `inner` named in `front` keeps its place there
    m.extend(fields);
    for (k, x) in back {
        m.insert((*k).to_string(), x.clone());
    }
    Value::Object(m).serialize(s)
}

/// An object's fields.
type Fields = Map<String, Value>;

/// The object read, with the field `key` taken out.
fn take_field<'de, D: Deserializer<'de>>(
    d: D,
    key: &str,
) -> Result<(Option<Value>, Fields), D::Error> {
    match Value::deserialize(d)? {
        Value::Object(mut m) => {
            let k = m.shift_remove(key);
            Ok((k, m))
        }
        other => Err(D::Error::custom(format!(
            "expected an object, found {other}"
        ))),
    }
}

fn read<T: DeserializeOwned, E: serde::de::Error>(m: Map<String, Value>) -> Result<T, E> {
    serde_json::from_value(Value::Object(m)).map_err(E::custom)
}

fn tag_str<E: serde::de::Error>(key: &'static str, tag: Option<Value>) -> Result<String, E> {
    match tag {
        Some(Value::String(s)) => Ok(s),
        Some(other) => Err(E::custom(format!(
            "\"{key}\" must be a string, found {other}"
        ))),
        None => Err(E::missing_field(key)),
    }
}

fn unknown<E: serde::de::Error>(tag: &str, expected: &'static [&'static str]) -> E {
    E::unknown_variant(tag, expected)
}

/// The fields of a variant without its tag.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PointSeen {
    light: usize,
    seen: bool,
    irradiance: IrradianceEntry,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AreaSeen {
    light: usize,
    visible_fraction: Exact,
    visible: Vec<VisibleEntry>,
    irradiance: IrradianceEntry,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinearParts {
    light: usize,
    parts: Vec<PartEntry>,
    irradiance: IrradianceEntry,
}

impl Serialize for FaceLightEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            FaceLightEntry::Point {
                light,
                seen,
                irradiance,
            } => {
                #[derive(Serialize)]
                struct P<'a> {
                    seen: bool,
                    irradiance: &'a IrradianceEntry,
                }
                let p = P {
                    seen: *seen,
                    irradiance,
                };
                with_light_kind(s, *light, "point", &p)
            }
            FaceLightEntry::Linear {
                light,
                parts,
                irradiance,
            } => {
                #[derive(Serialize)]
                struct P<'a> {
                    parts: &'a [PartEntry],
                    irradiance: &'a IrradianceEntry,
                }
                with_light_kind(s, *light, "linear", &P { parts, irradiance })
            }
            FaceLightEntry::Area {
                light,
                visible_fraction,
                visible,
                irradiance,
            } => {
                #[derive(Serialize)]
                struct P<'a> {
                    visible_fraction: &'a Exact,
                    visible: &'a [VisibleEntry],
                    irradiance: &'a IrradianceEntry,
                }
                let p = P {
                    visible_fraction,
                    visible,
                    irradiance,
                };
                with_light_kind(s, *light, "area", &p)
            }
        }
    }
}

impl<'de> Deserialize<'de> for FaceLightEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (tag, m) = take_field(d, "kind")?;
        match tag_str::<D::Error>("kind", tag)?.as_str() {
            "point" => {
                let p: PointSeen = read(m)?;
                Ok(FaceLightEntry::Point {
                    light: p.light,
                    seen: p.seen,
                    irradiance: p.irradiance,
                })
            }
            "linear" => {
                let p: LinearParts = read(m)?;
                Ok(FaceLightEntry::Linear {
                    light: p.light,
                    parts: p.parts,
                    irradiance: p.irradiance,
                })
            }
            "area" => {
                let p: AreaSeen = read(m)?;
                Ok(FaceLightEntry::Area {
                    light: p.light,
                    visible_fraction: p.visible_fraction,
                    visible: p.visible,
                    irradiance: p.irradiance,
                })
            }
            t => Err(unknown(t, &["point", "linear", "area"])),
        }
    }
}

impl Serialize for LightEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // "kind" after "light", as the other entries name their light first
        match self {
            LightEntry::Point(l) => with_light_kind(s, l.light, "point", l),
            LightEntry::Linear(l) => with_light_kind(s, l.light, "linear", l),
            LightEntry::Area(l) => with_light_kind(s, l.light, "area", l),
            LightEntry::Distant(l) => with_light_kind(s, l.light, "distant", l),
            LightEntry::DistantArea(l) => with_light_kind(s, l.light, "distant_area", l),
        }
    }
}

fn with_light_kind<S: Serializer, T: Serialize>(
    s: S,
    light: usize,
    kind: &str,
    inner: &T,
) -> Result<S::Ok, S::Error> {
    with_fields(
        s,
        &[("light", light.into()), ("kind", kind.into())],
        inner,
        &[],
    )
}

impl<'de> Deserialize<'de> for LightEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (tag, m) = take_field(d, "kind")?;
        match tag_str::<D::Error>("kind", tag)?.as_str() {
            "point" => Ok(LightEntry::Point(read(m)?)),
            "linear" => Ok(LightEntry::Linear(read(m)?)),
            "area" => Ok(LightEntry::Area(read(m)?)),
            "distant" => Ok(LightEntry::Distant(read(m)?)),
            "distant_area" => Ok(LightEntry::DistantArea(read(m)?)),
            t => Err(unknown(
                t,
                &["point", "linear", "area", "distant", "distant_area"],
            )),
        }
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EvFields {
    vertex: VertexRef,
    edge: EdgeRef,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EeeFields {
    edges: Vec<EdgeRef>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FaceFields {
    polygon: PolygonRef,
}

impl CriticalKindEntry {
    fn serialize_with<S: Serializer>(
        &self,
        s: S,
        back: &[(&str, Value)],
    ) -> Result<S::Ok, S::Error> {
        match self {
            CriticalKindEntry::Ev { vertex, edge } => with_fields(
                s,
                &[("kind", "ev".into())],
                &EvFields {
                    vertex: *vertex,
                    edge: *edge,
                },
                back,
            ),
            CriticalKindEntry::Eee { edges } => with_fields(
                s,
                &[("kind", "eee".into())],
                &EeeFields {
                    edges: edges.clone(),
                },
                back,
            ),
            CriticalKindEntry::Face { polygon } => with_fields(
                s,
                &[("kind", "face".into())],
                &FaceFields { polygon: *polygon },
                back,
            ),
        }
    }

    fn read<E: serde::de::Error>(tag: Option<Value>, m: Map<String, Value>) -> Result<Self, E> {
        match tag_str::<E>("kind", tag)?.as_str() {
            "ev" => {
                let f: EvFields = read(m)?;
                Ok(CriticalKindEntry::Ev {
                    vertex: f.vertex,
                    edge: f.edge,
                })
            }
            "eee" => Ok(CriticalKindEntry::Eee {
                edges: read::<EeeFields, E>(m)?.edges,
            }),
            "face" => Ok(CriticalKindEntry::Face {
                polygon: read::<FaceFields, E>(m)?.polygon,
            }),
            t => Err(unknown(t, &["ev", "eee", "face"])),
        }
    }
}

impl Serialize for CriticalKindEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.serialize_with(s, &[])
    }
}

impl<'de> Deserialize<'de> for CriticalKindEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (tag, m) = take_field(d, "kind")?;
        CriticalKindEntry::read(tag, m)
    }
}

impl Serialize for CriticalEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let t = serde_json::to_value(&self.t).map_err(S::Error::custom)?;
        self.kind
            .serialize_with(s, &[("t", t), ("changes_map", self.changes_map.into())])
    }
}

impl<'de> Deserialize<'de> for CriticalEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (tag, mut m) = take_field(d, "kind")?;
        let t = m
            .shift_remove("t")
            .ok_or_else(|| D::Error::missing_field("t"))?;
        let changes = m
            .shift_remove("changes_map")
            .ok_or_else(|| D::Error::missing_field("changes_map"))?;
        Ok(CriticalEntry {
            kind: CriticalKindEntry::read(tag, m)?,
            t: serde_json::from_value(t).map_err(D::Error::custom)?,
            changes_map: serde_json::from_value(changes).map_err(D::Error::custom)?,
        })
    }
}

impl Serialize for TraceEndEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct C<'a> {
            critical: &'a [CriticalKindEntry],
        }
        #[derive(Serialize)]
        struct L<'a> {
            light_end: usize,
            events: &'a [CriticalKindEntry],
        }
        match self {
            TraceEndEntry::Critical(ks) => C { critical: ks }.serialize(s),
            TraceEndEntry::LightEnd { light_end, events } => L {
                light_end: *light_end,
                events,
            }
            .serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for TraceEndEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct L {
            light_end: usize,
            events: Vec<CriticalKindEntry>,
        }
        let (critical, m) = take_field(d, "critical")?;
        match critical {
            Some(ks) if m.is_empty() => Ok(TraceEndEntry::Critical(
                serde_json::from_value(ks).map_err(D::Error::custom)?,
            )),
            Some(_) => Err(D::Error::custom("a \"critical\" end has no other field")),
            None => {
                let l: L = read(m)?;
                Ok(TraceEndEntry::LightEnd {
                    light_end: l.light_end,
                    events: l.events,
                })
            }
        }
    }
}

impl Serialize for ShadowEdgeEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            ShadowEdgeEntry::Cast(e) => e.serialize(s),
            ShadowEdgeEntry::Traced(e) => with_source(s, e, "traced"),
            ShadowEdgeEntry::Contact(e) => with_source(s, e, "contact"),
            ShadowEdgeEntry::Area(e) => with_source(s, e, "area"),
        }
    }
}

/// `inner`'s fields with `"source": source` after `"kind"`.
fn with_source<S: Serializer, T: Serialize>(
    s: S,
    inner: &T,
    source: &str,
) -> Result<S::Ok, S::Error> {
    use serde::ser::Error as _;
    let Value::Object(mut fields) = serde_json::to_value(inner).map_err(S::Error::custom)? else {
        return Err(S::Error::custom("an object"));
    };
    let kind = fields.shift_remove("kind").unwrap_or(Value::Null);
    let mut m = Map::new();
    m.insert("kind".into(), kind);
    m.insert("source".into(), source.into());
    m.extend(fields);
    Value::Object(m).serialize(s)
}

impl<'de> Deserialize<'de> for ShadowEdgeEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (source, mut m) = take_field(d, "source")?;
        match source {
            Some(Value::String(s)) if s == "traced" => Ok(ShadowEdgeEntry::Traced(read(m)?)),
            Some(Value::String(s)) if s == "contact" => Ok(ShadowEdgeEntry::Contact(read(m)?)),
            Some(Value::String(s)) if s == "area" => Ok(ShadowEdgeEntry::Area(read(m)?)),
            Some(Value::String(s)) => Err(unknown(&s, &["traced", "contact", "area"])),
            other => {
                if let Some(v) = other {
                    m.insert("source".into(), v);
                }
                Ok(ShadowEdgeEntry::Cast(read(m)?))
            }
        }
    }
}
