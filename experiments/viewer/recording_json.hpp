#pragma once
// The recording file (format "walker-recording", version 1, experiments/RECORDING.md): a
// trial's geometry, setup, result, columnar frames and events in one JSON document, read
// by `walker view`. Numbers in the frames are fixed-point integers (value = integer x the
// column's scale), which keeps a 60 s trial at 50 Hz near 3 MB.
#include <string>

#include <nlohmann/json.hpp>

#include "sim/trial.hpp"

namespace walker {

inline constexpr const char* kRecordingFormat = "walker-recording";
inline constexpr int kRecordingVersion = 1;

// `setup` ({"condition", "reflexes"}) and `context` (make_context) are copied as given.
nlohmann::ordered_json recording_json(const TrialRecording& rec, const TrialResult& result,
                                      const nlohmann::ordered_json& setup, const nlohmann::ordered_json& context);

// Checks a parsed recording strictly: format, version, every required key and type, the
// length of every column, finite unit quaternions, increasing times, known support phases
// and event kinds, body indices in range. Throws ConfigError naming `file` and the JSON path.
void check_recording(const nlohmann::json& doc, const std::string& file);

// Reads, parses and checks a recording file (ConfigError on any problem, naming the file).
nlohmann::json read_recording_file(const std::string& path);

}  // namespace walker
