#include "figures/entry_labels.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "experiment/types/algorithms/pmmh_type.h"

namespace bps {
namespace {

bool AllDifferent(const std::vector<std::string>& labels) {
  return std::set<std::string>(labels.begin(), labels.end()).size() == labels.size();
}

std::vector<std::string> Words(const std::string& name) {
  std::vector<std::string> words;
  std::stringstream stream(name);
  for (std::string word; std::getline(stream, word, '-');) words.push_back(word);
  return words;
}

// The words of `name` that not every preset name of the plan has.
std::string DifferingWords(const std::string& name, const std::vector<CompareEntry>& entries) {
  std::string result;
  for (const std::string& word : Words(name)) {
    bool shared = true;
    for (const CompareEntry& entry : entries) {
      const std::vector<std::string> other = Words(entry.name);
      if (std::find(other.begin(), other.end(), word) == other.end()) shared = false;
    }
    if (!shared) result += (result.empty() ? "" : " ") + word;
  }
  return result;
}

}  // namespace

std::string AlgorithmLabel(const Experiment& experiment) {
  const std::string& type = experiment.algorithm.type();
  if (type == "pmmh") {
    const bool adaptive = experiment.algorithm.Holds<PmmhSpec>() &&
                          experiment.algorithm.As<PmmhSpec>().adaptive.has_value();
    return adaptive ? "adaptive MCMC" : "MCMC";
  }
  if (type == "enac") return "eNAC";
  if (type == "gpomdp") return "GPOMDP";
  if (type == "reinforce") return "REINFORCE";
  if (type == "adaptive_pd") return "adaptive PD";
  return type;
}

std::vector<std::string> EntryLabels(const ComparePlan& plan) {
  const std::vector<CompareEntry>& entries = plan.entries;
  std::vector<std::string> labels;
  for (const CompareEntry& entry : entries) labels.push_back(AlgorithmLabel(entry.experiment));
  if (AllDifferent(labels)) return labels;

  // Add one qualifier to the entries whose algorithm another entry shares: the first of the
  // reward, the particle count and the differing words that tells that algorithm's entries apart.
  std::vector<std::string> qualified = labels;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::vector<std::size_t> same;  // the entries sharing entry i's algorithm label
    for (std::size_t j = 0; j < entries.size(); ++j) {
      if (labels[j] == labels[i]) same.push_back(j);
    }
    if (same.size() == 1) continue;
    const auto differs = [&](auto qualifier) {
      std::set<std::string> values;
      for (std::size_t j : same) values.insert(qualifier(entries[j]));
      return values.size() == same.size();
    };
    const auto reward = [](const CompareEntry& entry) {
      return entry.experiment.reward.type() + " reward";
    };
    const auto particles = [](const CompareEntry& entry) {
      return "N = " + std::to_string(entry.rollouts_per_iteration);
    };
    const auto words = [&](const CompareEntry& entry) {
      return DifferingWords(entry.name, entries);
    };
    if (differs(reward)) {
      qualified[i] += ", " + reward(entries[i]);
    } else if (entries[i].experiment.algorithm.type() == "pmmh" && differs(particles)) {
      qualified[i] += ", " + particles(entries[i]);
    } else if (differs(words) && !words(entries[i]).empty()) {
      qualified[i] += ", " + words(entries[i]);
    } else {
      qualified[i] = entries[i].name;
    }
  }
  if (AllDifferent(qualified)) return qualified;
  labels.clear();
  for (const CompareEntry& entry : entries) labels.push_back(entry.name);
  return labels;
}

}  // namespace bps
