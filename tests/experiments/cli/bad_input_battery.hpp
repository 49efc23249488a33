#pragma once
// The rule of the bad-input battery and the helpers its cases share (test_bad_inputs.cpp: inputs;
// test_bad_output_paths.cpp: what is at an output path). A case runs the real walker binary in a
// folder of its own, which is also its working folder, and must
//   - exit 2 (a usage or config error, never 0, 1 or a crash),
//   - name the culprit (the option, the key or the path) in its message,
//   - write nothing: the folder holds exactly what the case put there before, byte for byte
//     (no new file, no changed file or mode, no empty output folder, a link still the same link,
//     a FIFO or device node still one).
// {d} in a case stands for its folder, {src} for the checkout, {ref} for the reference folder.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/experiments/walker_process.hpp"

namespace walker::testing {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;    // the test's name
  std::string args;    // the walker command line
  std::string needle;  // what the message must name
  std::function<void(const fs::path& dir)> prepare = {};  // files the case needs, made before the snapshot
};

// gtest prints a case by this (instead of its bytes).
inline void PrintTo(const BadInput& b, std::ostream* os) { *os << "walker " << b.args; }

inline const std::string& source_dir() {
  static const std::string s = WALKER_SOURCE_DIR;
  return s;
}

inline std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// Every entry under dir by what it is, never following a link and never opening a FIFO or a
// device: a regular file by its mode and bytes, a folder by its mode, a link by its target, a
// FIFO or device node by its kind (and numbers). The "nothing was written" check.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) continue;
    const std::string mode = "mode " + std::to_string(st.st_mode & 07777) + ": ";
    std::string what;
    if (S_ISREG(st.st_mode)) what = mode + file_text(p);
    else if (S_ISDIR(st.st_mode)) what = mode + "<folder>";
    else if (S_ISLNK(st.st_mode)) what = "<link to " + fs::read_symlink(p).string() + ">";
    else if (S_ISFIFO(st.st_mode)) what = mode + "<fifo>";
    else if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
      what = mode + "<device " + std::to_string(static_cast<unsigned long long>(st.st_rdev)) + ">";
    else what = mode + "<other>";
    entries[fs::relative(p, dir).string()] = what;
  }
  return entries;
}

inline nlohmann::ordered_json committed(const std::string& relative) {
  return nlohmann::ordered_json::parse(file_text(source_dir() + "/" + relative));
}

// A file made from a committed JSON file with one change.
inline std::function<void(const fs::path&)> edited(const std::string& from, const std::string& to,
                                                   const std::function<void(nlohmann::ordered_json&)>& edit) {
  return [=](const fs::path& d) {
    nlohmann::ordered_json j = committed(from);
    edit(j);
    put(d / to, j.dump(2));
  };
}

inline std::function<void(const fs::path&)> text_file(const std::string& name, const std::string& text) {
  return [=](const fs::path& d) { put(d / name, text); };
}

// Several preparations, in order.
inline std::function<void(const fs::path&)> all_of(std::vector<std::function<void(const fs::path&)>> steps) {
  return [=](const fs::path& d) {
    for (const auto& s : steps) s(d);
  };
}

inline std::function<void(const fs::path&)> gait_edited(const std::function<void(nlohmann::ordered_json&)>& edit) {
  return edited("core/data/hoap2_gait.json", "gait.json", edit);
}

// The turning spec, renamed "mine" and without its findings (which name other tables), changed.
inline std::function<void(const fs::path&)> spec_edited(const std::function<void(nlohmann::ordered_json&)>& edit,
                                                        const std::string& name = "spec.json") {
  return edited("experiments/data/specs/turning.json", name, [=](nlohmann::ordered_json& j) {
    j["id"] = "mine";
    j.erase("findings");
    edit(j);
  });
}

// A JSON text nested `levels` deep ([[[...1...]]]), inside `prefix` ... `suffix`.
inline std::string deep_json(std::size_t levels, const std::string& prefix = "", const std::string& suffix = "") {
  return prefix + std::string(levels, '[') + "1" + std::string(levels, ']') + suffix;
}

// Runs a walker command in the case's folder as part of its preparation; it must succeed.
inline void run_for_case(const std::string& args, const fs::path& d) {
  const auto o = run_walker(replace_all(args, "{d}", d.string()));
  if (o.code != 0) throw std::runtime_error("preparing: walker " + args + " failed: " + o.output);
}

// A finished quick run of the stand table with its checkpoint kept in {d}/out, then `edit`
// applied to the checkpoint's text: the start of a --resume case. One thread, so that the
// checkpoint's records are in row order (with two, row 1 can finish first: seen in CI).
inline const char* stand_run() {
  return "reproduce --quick --only static_foot_force_sum --replays none --no_figures --threads 1 --out {d}/out";
}
inline std::function<void(const fs::path&)> checkpoint_edited(const std::function<std::string(std::string)>& edit) {
  return [=](const fs::path& d) {
    run_for_case(std::string(stand_run()) + " --keep_checkpoint", d);
    const fs::path ck = d / "out" / "reproduce.checkpoint.jsonl";
    put(ck, edit(file_text(ck)));
  };
}

// The second line of a checkpoint (its first record), changed by replacing `from` with `to`.
inline std::function<std::string(std::string)> in_first_record(const std::string& from, const std::string& to) {
  return [=](std::string text) {
    const std::size_t begin = text.find('\n') + 1, at = text.find(from, begin);
    if (at == std::string::npos || at > text.find('\n', begin)) throw std::runtime_error("no '" + from + "' in record 1");
    return text.replace(at, from.size(), to);
  };
}

inline std::string fill_case(const std::string& s, const fs::path& dir) {
  return replace_all(replace_all(replace_all(s, "{d}", dir.string()), "{src}", source_dir()), "{ref}", WALKER_REFERENCE_DIR);
}

// The rule, for a case whose folder `dir` is prepared: run it inside `dir` (an output that a
// default relative path - results/, sweeps/, optimize.json - would put in the working folder is
// caught by the snapshot too) and check exit 2, the culprit named and nothing written.
inline void expect_refused_and_nothing_written(const BadInput& b, const fs::path& dir) {
  const auto before = snapshot(dir);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const auto o = run_walker(fill_case(b.args, dir));
  fs::current_path(cwd);
  EXPECT_EQ(o.code, 2) << fill_case(b.args, dir) << "\n" << o.output;
  EXPECT_NE(o.output.find(fill_case(b.needle, dir)), std::string::npos)
      << "the message must name " << fill_case(b.needle, dir) << ":\n" << o.output;
  const auto after = snapshot(dir);
  for (const auto& [path, content] : after) {
    const auto it = before.find(path);
    EXPECT_TRUE(it != before.end()) << "written: " << path;
    if (it != before.end()) {
      EXPECT_TRUE(it->second == content) << "changed: " << path;
    }
  }
  EXPECT_EQ(before.size(), after.size()) << "files removed";
}

}  // namespace walker::testing
