//! Damaged recordings: CRCs, cut files, hostile lengths, lost chunks reported.

use std::collections::BTreeMap;
use std::path::Path;

use super::msgs::*;
use super::stream::ReadOptions;
use super::*;

fn scan(t: i64) -> LaserScan {
    LaserScan {
        header: Header::new(t, "laser"),
        angle_min: -2.356,
        angle_max: 2.356,
        angle_increment: 4.712 / 270.0,
        scan_time: 0.08,
        range_min: 0.02,
        range_max: 30.0,
        ranges: (0..271)
            .map(|i| 1.0 + (i as f32 + t as f32 * 1e-9) * 0.01)
            .collect(),
        ..Default::default()
    }
}

const T0: i64 = 10_000_000_000;
const STEP: i64 = 80_000_000;

/// 20 scans, about two per chunk, with the given chunk compression (`None`: stored plain).
fn write_mcap(path: &Path, compression: Option<mcap::Compression>) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let mut w = mcap::WriteOptions::new()
        .profile("ros2")
        .compression(compression)
        .chunk_size(Some(2000))
        .create(file)
        .unwrap();
    let schema = w
        .add_schema(
            LaserScan::SCHEMA_NAME,
            "ros2msg",
            LaserScan::definition().as_bytes(),
        )
        .unwrap();
    let ch = w
        .add_channel(schema, "/scan", "cdr", &BTreeMap::new())
        .unwrap();
    for i in 0..20u32 {
        let t = T0 + i as i64 * STEP;
        let header = mcap::records::MessageHeader {
            channel_id: ch,
            sequence: i,
            log_time: t as u64,
            publish_time: t as u64,
        };
        w.write_to_known_channel(&header, &scan(t).encode())
            .unwrap();
    }
    w.finish().unwrap();
}

fn times(rec: &Recording) -> Result<Vec<i64>, RecordingError> {
    Ok(rec.laser_scans()?.iter().map(|s| s.time_nanos).collect())
}

/// Offsets of the chunk records of an MCAP (by its summary's chunk index).
fn chunk_offsets(bytes: &[u8]) -> Vec<(u64, u64)> {
    let summary = mcap::Summary::read(bytes).unwrap().unwrap();
    summary
        .chunk_indexes
        .iter()
        .map(|c| (c.chunk_start_offset, c.chunk_length))
        .collect()
}

#[test]
fn a_flipped_byte_in_a_plain_chunk_is_a_reported_loss_not_a_changed_scan() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plain.mcap");
    write_mcap(&path, None);
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    assert!(chunks.len() >= 5, "{}", chunks.len());
    // a byte of a range value in the middle of the third chunk
    let (off, len) = chunks[2];
    let at = (off + len / 2 + 40) as usize;
    bytes[at] ^= 0x10;
    let bad = dir.path().join("bad.mcap");
    std::fs::write(&bad, &bytes).unwrap();
    let rec = Recording::open(&bad, &Topics::default()).unwrap();
    let got = times(&rec).unwrap();
    let all: Vec<i64> = (0..20).map(|i| T0 + i * STEP).collect();
    assert!(got.len() < 20 && got.len() >= 16, "{}", got.len());
    assert!(got.iter().all(|t| all.contains(t)));
    // the scans read are exactly the intact ones
    for s in rec.laser_scans().unwrap() {
        assert_eq!(s.msg, scan(s.time_nanos));
    }
    let losses = rec.losses();
    assert_eq!(losses.len(), 1, "{losses:?}");
    let l = &losses[0];
    assert_eq!(l.offset, off);
    assert!(l.reason.contains("CRC"), "{l}");
    let missing: Vec<i64> = all.iter().copied().filter(|t| !got.contains(t)).collect();
    assert_eq!(l.first_nanos, Some(missing[0]));
    assert_eq!(l.last_nanos, Some(*missing.last().unwrap()));
    let text = l.to_string();
    assert!(
        text.contains("bad.mcap") && text.contains(&format!("bytes {off}..")),
        "{text}"
    );

    // with the checks skipped the flipped value goes through unseen: that is what the
    // option is for, and why it is not the default
    let opts = ReadOptions {
        verify_crcs: false,
        ..ReadOptions::default()
    };
    let rec = Recording::open_with(&bad, &Topics::default(), opts).unwrap();
    assert_eq!(times(&rec).unwrap().len(), 20);
    assert!(rec.losses().is_empty());
}

#[test]
fn a_zstd_chunk_with_a_bad_crc_is_lost_and_the_rest_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("z.mcap");
    write_mcap(&path, Some(mcap::Compression::Zstd));
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    // the chunk's stored CRC (after opcode, length, two times and the size)
    let (off, _) = chunks[1];
    bytes[off as usize + 9 + 24] ^= 0x01;
    std::fs::write(&path, &bytes).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let n = times(&rec).unwrap().len();
    assert!((16..20).contains(&n), "{n}");
    assert_eq!(rec.losses().len(), 1);
    assert!(rec.losses()[0].reason.contains("CRC mismatch"));
}

#[test]
fn a_truncated_mcap_yields_its_complete_chunks() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cut.mcap");
    write_mcap(&path, Some(mcap::Compression::Zstd));
    let bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    // cut in the middle of the fifth chunk: the summary and footer are gone
    let (off, len) = chunks[4];
    let cut = (off + len / 2) as usize;
    std::fs::write(&path, &bytes[..cut]).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    assert!(rec.has_topic("/scan"));
    let got = times(&rec).unwrap();
    // the first four chunks are whole
    let full_dir = tempfile::tempdir().unwrap();
    let full = full_dir.path().join("full.mcap");
    std::fs::write(&full, &bytes).unwrap();
    let all = times(&Recording::open(&full, &Topics::default()).unwrap()).unwrap();
    assert!(got.len() >= 4 && got.len() < all.len(), "{}", got.len());
    assert_eq!(got[..], all[..got.len()]);
    let losses = rec.losses();
    assert_eq!(losses.len(), 1, "{losses:?}");
    assert_eq!(losses[0].offset, off);
    assert_eq!(losses[0].end_offset, cut as u64);
    assert_eq!(losses[0].first_nanos, Some(*got.last().unwrap()));
    assert!(losses[0].reason.contains("cut short"), "{}", losses[0]);
}

#[test]
fn a_hostile_record_length_inside_a_chunk_allocates_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("len.mcap");
    write_mcap(&path, None);
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    // the first record inside the second chunk (after the chunk header, no compression
    // string) claims 12 GB
    let (off, _) = chunks[1];
    let first = off as usize + 9 + 8 + 8 + 8 + 4 + 4 + 8;
    bytes[first + 1..first + 9].copy_from_slice(&12_000_000_000u64.to_le_bytes());
    std::fs::write(&path, &bytes).unwrap();
    for verify_crcs in [true, false] {
        let opts = ReadOptions {
            verify_crcs,
            ..ReadOptions::default()
        };
        let rec = Recording::open_with(&path, &Topics::default(), opts).unwrap();
        let n = times(&rec).unwrap().len();
        assert!((16..20).contains(&n), "{n}");
        assert_eq!(rec.losses().len(), 1);
    }
}

#[test]
fn a_chunk_over_the_limit_is_a_named_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.mcap");
    write_mcap(&path, None);
    let opts = ReadOptions {
        max_record_bytes: 1000,
        ..ReadOptions::default()
    };
    // the summary itself is over such a limit, so the chunks are met at open already
    let e = match Recording::open_with(&path, &Topics::default(), opts) {
        Err(e) => e,
        Ok(rec) => times(&rec).unwrap_err(),
    };
    assert!(matches!(e, RecordingError::TooLarge { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("big.mcap") && msg.contains("byte ") && msg.contains("over the limit of 1000"),
        "{msg}"
    );
}

#[test]
fn a_damaged_chunk_length_is_skipped_by_the_chunk_index() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("l.mcap");
    write_mcap(&path, Some(mcap::Compression::Lz4));
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    let (off, _) = chunks[2];
    bytes[off as usize + 1..off as usize + 9].copy_from_slice(&7u64.to_le_bytes());
    std::fs::write(&path, &bytes).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let n = times(&rec).unwrap().len();
    assert!((16..20).contains(&n), "{n}");
    let l = &rec.losses()[0];
    assert_eq!((l.offset, l.end_offset), (off, chunks[3].0));
}

#[test]
fn garbage_between_chunks_is_skipped_by_the_chunk_signature() {
    // no summary to find the chunks by: cut the footer and flip an opcode
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("g.mcap");
    write_mcap(&path, Some(mcap::Compression::Zstd));
    let mut bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    let (off, _) = chunks[2];
    bytes[off as usize] = 0xee;
    bytes.truncate(chunks.last().unwrap().0 as usize);
    std::fs::write(&path, &bytes).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let got = times(&rec).unwrap();
    assert!(got.len() >= 12, "{}", got.len());
    let l = &rec.losses()[0];
    assert_eq!((l.offset, l.end_offset), (off, chunks[3].0));
    assert!(l.reason.contains("opcode 0xee"), "{l}");
}

#[test]
fn nothing_readable_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("n.mcap");
    write_mcap(&path, None);
    let bytes = std::fs::read(&path).unwrap();
    let chunks = chunk_offsets(&bytes);
    std::fs::write(&path, &bytes[..chunks[0].0 as usize + 30]).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let e = rec.each_message(&mut |_, _, _| {}).unwrap_err().to_string();
    assert!(
        e.contains("nothing could be read") && e.contains("n.mcap"),
        "{e}"
    );
}

#[test]
fn a_directory_is_not_a_recording() {
    let dir = tempfile::tempdir().unwrap();
    let e = Recording::open(dir.path(), &Topics::default())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("is a directory"), "{e}");
}
