#include "link/host/episode_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

namespace bps::link {

namespace {

// Round-trip text of a double (17 significant digits).
std::string Exact(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

const char* EpisodeStatusName(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kCompleted: return "completed";
    case EpisodeStatus::kFailed: return "failed";
    case EpisodeStatus::kAborted: return "aborted";
  }
  return "unknown";
}

bool ParseEpisodeStatus(const std::string& text, EpisodeStatus* status) {
  for (EpisodeStatus candidate :
       {EpisodeStatus::kCompleted, EpisodeStatus::kFailed, EpisodeStatus::kAborted}) {
    if (text == EpisodeStatusName(candidate)) {
      *status = candidate;
      return true;
    }
  }
  return false;
}

void EpisodeLog::set_iteration(int iteration) {
  std::lock_guard lock(mutex_);
  iteration_ = iteration;
}

int EpisodeLog::iteration() const {
  std::lock_guard lock(mutex_);
  return iteration_;
}

void EpisodeLog::Append(EpisodeLogEntry entry) {
  std::lock_guard lock(mutex_);
  entries_.push_back(std::move(entry));
}

std::vector<EpisodeLogEntry> EpisodeLog::entries() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

void EpisodeLog::Assign(std::vector<EpisodeLogEntry> entries) {
  std::lock_guard lock(mutex_);
  entries_ = std::move(entries);
}

std::size_t EpisodeLog::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

std::uint32_t EpisodeLog::NextEpisodeId() const {
  std::lock_guard lock(mutex_);
  std::uint32_t largest = 0;
  for (const EpisodeLogEntry& entry : entries_) largest = std::max(largest, entry.episode_id);
  return largest + 1;
}

std::string EpisodeLog::ToCsv(int parameter_dim) const {
  std::string csv = "iteration,episode_id";
  for (int k = 1; k <= parameter_dim; ++k) csv += ",theta_" + std::to_string(k);
  csv += ",outcome,cause,return,failed_step,samples,resent_samples,start_time,duration\n";
  for (const EpisodeLogEntry& entry : entries()) {
    csv += std::to_string(entry.iteration) + "," + std::to_string(entry.episode_id);
    for (int k = 0; k < parameter_dim; ++k) {
      csv += "," + (k < static_cast<int>(entry.theta.size()) ? Exact(entry.theta[k]) : "");
    }
    csv += std::string(",") + EpisodeStatusName(entry.status) + "," + entry.cause + "," +
           Exact(entry.discounted_return) + "," + std::to_string(entry.failed_step) + "," +
           std::to_string(entry.samples) + "," + std::to_string(entry.resent_samples) + "," +
           Exact(entry.start_time) + "," + Exact(entry.duration) + "\n";
  }
  return csv;
}

std::string EpisodeLog::ToJson() const {
  nlohmann::json array = nlohmann::json::array();
  for (const EpisodeLogEntry& entry : entries()) {
    array.push_back({{"iteration", entry.iteration},
                     {"episode_id", entry.episode_id},
                     {"theta", entry.theta},
                     {"outcome", EpisodeStatusName(entry.status)},
                     {"cause", entry.cause},
                     {"return", entry.discounted_return},
                     {"failed_step", entry.failed_step},
                     {"samples", entry.samples},
                     {"resent_samples", entry.resent_samples},
                     {"start_time", entry.start_time},
                     {"duration", entry.duration}});
  }
  return array.dump();
}

std::vector<EpisodeLogEntry> EpisodeLog::FromJson(const std::string& text) {
  std::vector<EpisodeLogEntry> entries;
  nlohmann::json array;
  try {
    array = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("episode log: malformed JSON: ") + error.what());
  }
  if (!array.is_array()) throw std::invalid_argument("episode log: expected an array");
  for (std::size_t i = 0; i < array.size(); ++i) {
    const nlohmann::json& item = array[i];
    try {
      EpisodeLogEntry entry;
      entry.iteration = item.at("iteration").get<int>();
      entry.episode_id = item.at("episode_id").get<std::uint32_t>();
      entry.theta = item.at("theta").get<std::vector<double>>();
      if (!ParseEpisodeStatus(item.at("outcome").get<std::string>(), &entry.status)) {
        throw std::invalid_argument("unknown outcome");
      }
      entry.cause = item.at("cause").get<std::string>();
      // A return is finite (an aborted episode's is 0), so JSON numbers suffice.
      entry.discounted_return = item.at("return").get<double>();
      entry.failed_step = item.at("failed_step").get<int>();
      entry.samples = item.at("samples").get<int>();
      entry.resent_samples = item.at("resent_samples").get<int>();
      entry.start_time = item.at("start_time").get<double>();
      entry.duration = item.at("duration").get<double>();
      entries.push_back(std::move(entry));
    } catch (const std::exception& error) {
      throw std::invalid_argument("episode log: entry " + std::to_string(i) + ": " +
                                  error.what());
    }
  }
  return entries;
}

}  // namespace bps::link
