//! The labeled corpus as the experiments see it, and "the dataset in numbers": frames,
//! duration, sessions, participants, interactions, class shares, fold sizes.

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use crate::catalogue::Label;
use crate::learn::folds::{paper_fold_sizes, FoldSize};
use crate::table::Table;

use super::ReproduceError;

/// The numbers of the paper's "The dataset in numbers" section, measured on a corpus.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DatasetNumbers {
    pub frames: usize,
    pub duration_s: f64,
    pub sessions: usize,
    pub sessions_per_scenario: BTreeMap<i64, usize>,
    pub participants: usize,
    pub interactions: usize,
    pub interacting_participants: usize,
    pub participants_in_both_scenarios: usize,
    /// Frames per class, five classes.
    pub counts5: BTreeMap<String, usize>,
    /// Frames per class after the 3-class map.
    pub counts3: BTreeMap<String, usize>,
    pub frames3: usize,
    pub fold5: FoldSize,
    pub fold3: FoldSize,
}

/// h:mm:ss, as the paper writes its recording time.
pub fn hms(seconds: f64) -> String {
    let s = seconds.round() as u64;
    format!("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60)
}

/// Measures a labeled corpus (`corpus.parquet`: session, time_nanos, features, label,
/// participants, target_participant, scenario).
pub fn dataset_numbers(corpus: &Table, folds: usize) -> Result<DatasetNumbers, ReproduceError> {
    let labels = corpus.texts("label")?;
    let sessions = corpus.texts("session")?;
    let participants = corpus.texts("participants")?;
    let targets = corpus.texts("target_participant")?;
    let scenario = corpus.numbers("scenario")?;
    let mut counts5: BTreeMap<String, usize> = Label::ALL
        .iter()
        .map(|l| (l.as_str().to_string(), 0))
        .collect();
    let mut counts3: BTreeMap<String, usize> = Label::ALL
        .iter()
        .filter_map(|l| l.three_class())
        .map(|l| (l.as_str().to_string(), 0))
        .collect();
    let mut session_scenario: BTreeMap<&str, i64> = BTreeMap::new();
    let mut people_by_scenario: BTreeMap<i64, BTreeSet<&str>> = BTreeMap::new();
    let mut everyone: BTreeSet<&str> = BTreeSet::new();
    let mut interacting: BTreeSet<&str> = BTreeSet::new();
    let mut interactions = 0;
    for i in 0..labels.len() {
        let l = labels[i].as_str();
        *counts5.entry(l.to_string()).or_insert(0) += 1;
        if let Some(m) = Label::parse(l).and_then(|x| x.three_class()) {
            *counts3.entry(m.as_str().to_string()).or_insert(0) += 1;
        }
        let sc = scenario[i] as i64;
        session_scenario.insert(sessions[i].as_str(), sc);
        for p in participants[i].split(',').filter(|p| !p.is_empty()) {
            everyone.insert(p);
            people_by_scenario.entry(sc).or_default().insert(p);
        }
        // an interaction starts where an interact run starts within a session
        let starts = l == "interact"
            && (i == 0 || labels[i - 1] != "interact" || sessions[i - 1] != sessions[i]);
        if starts {
            interactions += 1;
        }
        if l == "interact" && !targets[i].is_empty() {
            interacting.insert(targets[i].as_str());
        }
    }
    let mut sessions_per_scenario = BTreeMap::new();
    for sc in session_scenario.values() {
        *sessions_per_scenario.entry(*sc).or_insert(0) += 1;
    }
    let both = match (people_by_scenario.get(&1), people_by_scenario.get(&2)) {
        (Some(a), Some(b)) => a.intersection(b).count(),
        _ => 0,
    };
    let c5: Vec<usize> = counts5.values().copied().filter(|&n| n > 0).collect();
    let c3: Vec<usize> = counts3.values().copied().filter(|&n| n > 0).collect();
    Ok(DatasetNumbers {
        frames: labels.len(),
        duration_s: labels.len() as f64 * 0.08,
        sessions: session_scenario.len(),
        sessions_per_scenario,
        participants: everyone.len(),
        interactions,
        interacting_participants: interacting.len(),
        participants_in_both_scenarios: both,
        frames3: counts3.values().sum(),
        counts5,
        counts3,
        fold5: paper_fold_sizes(&c5, folds),
        fold3: paper_fold_sizes(&c3, folds),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Column;

    #[test]
    fn numbers_of_a_tiny_corpus() {
        let mut t = Table::new();
        let labels = [
            "no_one",
            "will_interact",
            "interact",
            "interact",
            "leave_interact",
            "someone_around",
            "interact",
        ];
        t.push(
            "session",
            Column::Str(
                ["a", "a", "a", "a", "a", "b", "b"]
                    .map(String::from)
                    .to_vec(),
            ),
        );
        t.push("label", Column::Str(labels.map(String::from).to_vec()));
        t.push(
            "participants",
            Column::Str(
                ["", "P1", "P1", "P1", "P1", "P1,P2", "P1,P2"]
                    .map(String::from)
                    .to_vec(),
            ),
        );
        t.push(
            "target_participant",
            Column::Str(
                ["", "P1", "P1", "P1", "P1", "", "P2"]
                    .map(String::from)
                    .to_vec(),
            ),
        );
        t.push("scenario", Column::Int(vec![1, 1, 1, 1, 1, 2, 2]));
        let n = dataset_numbers(&t, 2).unwrap();
        assert_eq!(n.frames, 7);
        assert_eq!(n.interactions, 2);
        assert_eq!(n.participants, 2);
        assert_eq!(n.interacting_participants, 2);
        assert_eq!(n.participants_in_both_scenarios, 1);
        assert_eq!(n.counts5["interact"], 3);
        assert_eq!(n.counts3["someone_around"], 2);
        assert_eq!(n.frames3, 4);
        assert_eq!(hms(12_656.0), "3:30:56");
    }
}
