//! Reads an engage recording (or any ROS 2 / ROS 1 MCAP, or a ROS 1 bag, with the same
//! message types) and puts every message on the robot clock.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use std::sync::Mutex;

use super::bag::Bag;
use super::mcap_read::{McapFile, MAGIC};
use super::msgs::{LaserScan, RosMessage, TfMessage, TransformStamped};
use super::notes::{self, Note};
use super::ros1::{ros1_type_matches, ros1_type_name};
use super::session::{SessionInfo, NOTES_METADATA, SESSION_METADATA};
use super::stream::{announce, FileCursor, Loss, LossLog, ReadOptions};
use super::topics::{FoundTopic, Topics};
use super::RecordingError;

/// One channel as `engage inspect` shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelInfo {
    pub topic: String,
    pub schema_name: String,
    pub schema_encoding: String,
    pub message_encoding: String,
    pub message_count: u64,
    /// Robot-clock log time of the first and last message.
    pub first_nanos: i64,
    pub last_nanos: i64,
}

impl ChannelInfo {
    /// Mean message rate over the channel's span, Hz.
    pub fn rate_hz(&self) -> f64 {
        let span = (self.last_nanos - self.first_nanos) as f64 / 1e9;
        if self.message_count < 2 || span <= 0.0 {
            0.0
        } else {
            (self.message_count - 1) as f64 / span
        }
    }
}

/// A message as stored: log time and undecoded payload.
#[derive(Debug, Clone)]
pub struct RawMessage {
    pub log_time_nanos: i64,
    pub data: Vec<u8>,
}

/// A decoded message with its time on the robot clock (header stamp, shifted from the
/// Kinect clock when its topic is on it).
#[derive(Debug, Clone, PartialEq)]
pub struct Stamped<T> {
    pub time_nanos: i64,
    pub msg: T,
}

/// What the file is.
enum Store {
    Mcap {
        file: McapFile,
        /// Topic of each channel id.
        topics: HashMap<u16, String>,
    },
    Bag(Bag),
}

/// `topics` with absent defaults found by message type among `channels`, logged.
fn resolve_topics(
    topics: &Topics,
    channels: &BTreeMap<String, (String, String, String)>,
) -> (Topics, Vec<FoundTopic>) {
    let (resolved, found) = topics.resolve_by_type(
        channels
            .iter()
            .map(|(t, (ty, _, _))| (t.as_str(), ty.as_str())),
        ros1_type_matches,
    );
    for f in &found {
        tracing::info!(
            "{} topic {} absent; reading {}, the one channel of its type",
            f.role,
            f.default,
            f.found
        );
    }
    (resolved, found)
}

/// An opened recording.
pub struct Recording {
    path: PathBuf,
    store: Store,
    topics: Topics,
    found_topics: Vec<FoundTopic>,
    /// Session metadata (defaults when the recording has none, e.g. a researcher's own bag).
    pub session: SessionInfo,
    notes_csv: Option<String>,
    channels: BTreeMap<String, (String, String, String)>,
    /// What the reads so far found damaged, each once.
    losses: Mutex<Vec<Loss>>,
}

impl Recording {
    /// Opens and checks a recording: magic, summary (or, in a file cut short, the channels
    /// of its data section), metadata. Reads with [`ReadOptions::current`].
    pub fn open(path: &Path, topics: &Topics) -> Result<Self, RecordingError> {
        Self::open_with(path, topics, ReadOptions::current())
    }

    /// [`Recording::open`] with explicit read options.
    pub fn open_with(
        path: &Path,
        topics: &Topics,
        opts: ReadOptions,
    ) -> Result<Self, RecordingError> {
        let mut head = [0u8; 13];
        let mut f = FileCursor::open(path)?;
        let n = f.len.min(13) as usize;
        f.read_into(&mut head[..n])?;
        drop(f);
        if Bag::is_bag(&head[..n]) {
            let bag = Bag::open(path, opts)?;
            let channels = bag
                .connections
                .values()
                .map(|c| {
                    (
                        c.topic.clone(),
                        (
                            c.msg_type.clone(),
                            "ros1msg".to_string(),
                            "ros1".to_string(),
                        ),
                    )
                })
                .collect();
            let (topics, found_topics) = resolve_topics(topics, &channels);
            return Ok(Self {
                path: path.to_path_buf(),
                store: Store::Bag(bag),
                topics,
                found_topics,
                session: SessionInfo::default(),
                notes_csv: None,
                channels,
                losses: Mutex::new(Vec::new()),
            });
        }
        if n < 8 || &head[..8] != MAGIC {
            return Err(RecordingError::Corrupt {
                path: path.to_path_buf(),
                detail: "neither an MCAP file nor a ROS 1 bag (bad magic)".into(),
            });
        }
        let file = McapFile::open(path, opts)?;
        let mut session = SessionInfo::default();
        let mut notes_csv = None;
        for (name, md) in &file.metadata {
            if name == SESSION_METADATA {
                session =
                    SessionInfo::from_metadata(md).map_err(|detail| RecordingError::Corrupt {
                        path: path.to_path_buf(),
                        detail,
                    })?;
            } else if name == NOTES_METADATA {
                notes_csv = md.get("csv").cloned();
            }
        }
        let mut channels = BTreeMap::new();
        let mut ids = HashMap::new();
        for (id, ch) in &file.channels {
            ids.insert(*id, ch.topic.clone());
            channels.insert(
                ch.topic.clone(),
                (
                    ch.schema_name.clone(),
                    ch.schema_encoding.clone(),
                    ch.message_encoding.clone(),
                ),
            );
        }
        let (topics, found_topics) = resolve_topics(topics, &channels);
        Ok(Self {
            path: path.to_path_buf(),
            store: Store::Mcap { file, topics: ids },
            topics,
            found_topics,
            session,
            notes_csv,
            channels,
            losses: Mutex::new(Vec::new()),
        })
    }

    /// What the reads so far found damaged (each stretch once, also warned of on stderr).
    pub fn losses(&self) -> Vec<Loss> {
        self.losses
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    fn note_losses(&self, found: Vec<Loss>) {
        let mut all = self.losses.lock().unwrap_or_else(|e| e.into_inner());
        for l in found {
            if !all
                .iter()
                .any(|k| k.offset == l.offset && k.reason == l.reason)
            {
                announce(&l);
                all.push(l);
            }
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The topics read: those asked for, with absent defaults replaced by the one channel of
    /// their type (see [`Recording::found_topics`]).
    pub fn topics(&self) -> &Topics {
        &self.topics
    }

    /// The default topics that were absent and replaced by the one channel of their type.
    pub fn found_topics(&self) -> &[FoundTopic] {
        &self.found_topics
    }

    /// The error for a channel on `topic`, of ROS 2 type `schema`, that the recording lacks:
    /// it names the channels that carry that type instead (a bag with `/left_scan` and
    /// `/rear_scan` but no `/scan`).
    pub fn missing(&self, topic: &str, schema: &str) -> RecordingError {
        let mut others: Vec<String> = self
            .channels
            .iter()
            .filter(|(_, (name, _, enc))| {
                if enc == "ros1" {
                    ros1_type_matches(name, schema)
                } else {
                    name == schema
                }
            })
            .map(|(t, _)| t.clone())
            .collect();
        others.sort();
        RecordingError::MissingChannel {
            path: self.path.clone(),
            topic: topic.into(),
            others,
        }
    }

    /// Whether the recording has a channel on `topic`.
    pub fn has_topic(&self, topic: &str) -> bool {
        self.channels.contains_key(topic)
    }

    /// Schema name of the channel on `topic`.
    pub fn schema_of(&self, topic: &str) -> Option<&str> {
        self.channels.get(topic).map(|c| c.0.as_str())
    }

    /// Every channel with its message count and time span, sorted by topic. Reads the file.
    pub fn channels(&self) -> Result<Vec<ChannelInfo>, RecordingError> {
        let mut out: BTreeMap<String, ChannelInfo> = BTreeMap::new();
        for (topic, (schema_name, schema_encoding, message_encoding)) in &self.channels {
            out.insert(
                topic.clone(),
                ChannelInfo {
                    topic: topic.clone(),
                    schema_name: schema_name.clone(),
                    schema_encoding: schema_encoding.clone(),
                    message_encoding: message_encoding.clone(),
                    message_count: 0,
                    first_nanos: i64::MAX,
                    last_nanos: i64::MIN,
                },
            );
        }
        self.each_message(&mut |topic, t, _| {
            if let Some(c) = out.get_mut(topic) {
                c.message_count += 1;
                c.first_nanos = c.first_nanos.min(t);
                c.last_nanos = c.last_nanos.max(t);
            }
        })?;
        Ok(out.into_values().collect())
    }

    /// Calls `f(topic, log time, payload)` on every message of every intact chunk, in file
    /// order, reading the file chunk by chunk. What is damaged is skipped, warned of and
    /// kept (see [`Recording::losses`]); when nothing at all could be read that is an error.
    pub fn each_message(&self, f: &mut dyn FnMut(&str, i64, &[u8])) -> Result<(), RecordingError> {
        let mut log = LossLog::default();
        let mut count = 0usize;
        match &self.store {
            Store::Bag(bag) => bag.for_each_message(&mut log, &mut |c, t, data| {
                count += 1;
                f(&c.topic, t, data)
            })?,
            Store::Mcap { file, topics } => {
                let mut cursor = FileCursor::open(&self.path)?;
                let mut file = file.clone();
                file.each_message(&mut cursor, &mut log, &mut |id, t, data| {
                    count += 1;
                    if let Some(topic) = topics.get(&id) {
                        f(topic, t, data)
                    }
                })?;
            }
        }
        let losses = log.finish();
        if count == 0 {
            if let Some(first) = losses.first() {
                return Err(RecordingError::Unreadable {
                    path: self.path.clone(),
                    detail: first.to_string(),
                });
            }
        }
        self.note_losses(losses);
        Ok(())
    }

    /// Every message of the given topics, in file order, in one pass over the file.
    pub fn read_raw(
        &self,
        topics: &[&str],
    ) -> Result<HashMap<String, Vec<RawMessage>>, RecordingError> {
        let mut out: HashMap<String, Vec<RawMessage>> =
            topics.iter().map(|t| (t.to_string(), Vec::new())).collect();
        self.each_message(&mut |topic, t, data| {
            if let Some(v) = out.get_mut(topic) {
                v.push(RawMessage {
                    log_time_nanos: t,
                    data: data.to_vec(),
                });
            }
        })?;
        Ok(out)
    }

    /// Checks that `topic` carries `T`, then decodes `raw` onto the robot clock, requiring
    /// header stamps in non-decreasing order.
    pub fn decode<T: RosMessage>(
        &self,
        topic: &str,
        raw: &[RawMessage],
        stamp_of: impl Fn(&T) -> i64,
    ) -> Result<Vec<Stamped<T>>, RecordingError> {
        let ros1 = self.expect_schema::<T>(topic)?;
        let offset = if self.topics.on_kinect_clock(topic) {
            self.session.kinect_clock_offset_nanos
        } else {
            0
        };
        let mut out = Vec::with_capacity(raw.len());
        let mut prev = i64::MIN;
        for (index, r) in raw.iter().enumerate() {
            let decoded = if ros1 {
                T::decode_ros1(&r.data).expect("checked by expect_schema")
            } else {
                T::decode(&r.data)
            };
            let msg = decoded.map_err(|source| RecordingError::Decode {
                path: self.path.clone(),
                topic: topic.to_string(),
                index,
                log_time_nanos: r.log_time_nanos,
                source,
            })?;
            let time_nanos = stamp_of(&msg) + offset;
            if time_nanos < prev {
                return Err(RecordingError::Unsorted {
                    path: self.path.clone(),
                    topic: topic.to_string(),
                    index,
                    time_nanos,
                    previous_nanos: prev,
                });
            }
            prev = time_nanos;
            out.push(Stamped { time_nanos, msg });
        }
        Ok(out)
    }

    /// Reads and decodes one topic; `None` when the recording has no such channel.
    pub fn read<T: RosMessage>(
        &self,
        topic: &str,
        stamp_of: impl Fn(&T) -> i64,
    ) -> Result<Option<Vec<Stamped<T>>>, RecordingError> {
        if !self.has_topic(topic) {
            return Ok(None);
        }
        let mut raw = self.read_raw(&[topic])?;
        let raw = raw.remove(topic).unwrap_or_default();
        self.decode(topic, &raw, stamp_of).map(Some)
    }

    /// Checks that `topic` carries `T` in an encoding engage decodes; `true` for ROS 1.
    pub(crate) fn expect_schema<T: RosMessage>(&self, topic: &str) -> Result<bool, RecordingError> {
        let ros1_name = ros1_type_name(T::SCHEMA_NAME);
        // a type without a ROS 1 form answers None even to an empty payload
        let ros1_ok = T::decode_ros1(&[]).is_some();
        match self.channels.get(topic) {
            None => Err(self.missing(topic, T::SCHEMA_NAME)),
            Some((name, _, enc)) if name == T::SCHEMA_NAME && enc == "cdr" => Ok(false),
            Some((name, _, enc))
                if ros1_ok && enc == "ros1" && ros1_type_matches(name, T::SCHEMA_NAME) =>
            {
                Ok(true)
            }
            Some((name, _, enc)) => Err(RecordingError::UnknownSchema {
                path: self.path.clone(),
                topic: topic.into(),
                found: format!("{name} ({enc})"),
                expected: if ros1_ok {
                    format!("{} (cdr) or {ros1_name} (ros1)", T::SCHEMA_NAME)
                } else {
                    format!("{} (cdr)", T::SCHEMA_NAME)
                },
            }),
        }
    }

    /// Laser scans from `raw`, accepting ROS 2 CDR and ROS 1 encodings.
    pub fn decode_laser(
        &self,
        raw: &[RawMessage],
    ) -> Result<Vec<Stamped<LaserScan>>, RecordingError> {
        let topic = self.topics.laser.clone();
        self.decode(&topic, raw, |m: &LaserScan| m.header.stamp_nanos)
    }

    /// All laser scans of the recording.
    pub fn laser_scans(&self) -> Result<Vec<Stamped<LaserScan>>, RecordingError> {
        let topic = self.topics.laser.clone();
        if !self.has_topic(&topic) {
            return Err(self.missing(&topic, LaserScan::SCHEMA_NAME));
        }
        let mut raw = self.read_raw(&[&topic])?;
        self.decode_laser(&raw.remove(&topic).unwrap_or_default())
    }

    /// The static transforms of `/tf_static` (empty when the recording has none).
    pub fn static_transforms(&self) -> Result<Vec<TransformStamped>, RecordingError> {
        let topic = self.topics.tf_static.clone();
        Ok(self
            .read::<TfMessage>(&topic, |_| 0)?
            .unwrap_or_default()
            .into_iter()
            .flat_map(|m| m.msg.transforms)
            .collect())
    }

    /// The static transforms, then those of `/tf` when it is another topic (the odometry's
    /// `odom → base_link`, and mounts that a ROS 1 recording republishes there): what the
    /// laser's mount and, without an odometry topic, the robot's odometry are looked for in.
    pub fn transforms(&self) -> Result<Vec<TransformStamped>, RecordingError> {
        let mut all = self.static_transforms()?;
        if self.topics.tf != self.topics.tf_static {
            let topic = self.topics.tf.clone();
            let moving = self.read::<TfMessage>(&topic, |_| 0)?.unwrap_or_default();
            all.extend(moving.into_iter().flat_map(|m| m.msg.transforms));
        }
        Ok(all)
    }

    /// The experimenter notes carried in the recording, if any.
    pub fn notes(&self) -> Option<Result<Vec<Note>, notes::NotesError>> {
        let span = (self.session.end_nanos > self.session.start_nanos)
            .then_some((self.session.start_nanos, self.session.end_nanos));
        self.notes_csv
            .as_ref()
            .map(|csv| notes::parse_csv(csv, &self.path, span))
    }
}
