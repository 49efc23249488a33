#include "search/checkpoint.hpp"

#include "core/config_reader.hpp"
#include "core/fingerprint.hpp"
#include "core/json_text.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace walker {
namespace {

constexpr const char* kMagic = "walker-search";
constexpr int kVersion = 3;
constexpr const char* kCheckKey = ",\"check\":\"";

std::runtime_error io_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}


// `text` (one JSON object, dumped) with its integrity check spliced in as the last key: the
// check covers exactly the text before it, keyed by `key`.
std::string line_with_check(const std::string& text, const std::string& key) {
  const std::string check = fingerprint_hex(key + "\n" + text);
  return text.substr(0, text.size() - 1) + kCheckKey + check + "\"}\n";
}

// Whether `line` (no '\n') ends with a check that matches its text under `key`; `body` gets the
// text the check covers.
enum class LineCheck { ok, absent, fails };
LineCheck line_check(const std::string& line, const std::string& key) {
  const std::size_t at = line.rfind(kCheckKey);
  const std::size_t digits = at == std::string::npos ? 0 : at + std::strlen(kCheckKey);
  if (at == std::string::npos || line.size() != digits + 16 + 2 || line.compare(line.size() - 2, 2, "\"}") != 0)
    return LineCheck::absent;
  const std::string body = line.substr(0, at) + "}";
  return fingerprint_hex(key + "\n" + body) == line.substr(digits, 16) ? LineCheck::ok : LineCheck::fails;
}

std::string header_line(const std::string& hash, const RunIdentity& identity, const nlohmann::json& extra) {
  nlohmann::ordered_json h;
  h["checkpoint"] = kMagic;
  h["version"] = kVersion;
  h["spec_hash"] = hash;
  nlohmann::ordered_json id = nlohmann::ordered_json::object();
  for (const auto& [part, value] : identity) id[part] = value;
  h["identity"] = id;
  if (extra.is_object())
    for (const auto& [k, v] : extra.items())
      if (k != "check") h[k] = nlohmann::ordered_json::parse(v.dump());
  return line_with_check(dump_lenient(h), "");  // the header's own check: it holds the spec hash
}

bool params_match(const nlohmann::json& params, const ParamRow& row) {
  if (!params.is_object() || params.size() != row.size()) return false;
  for (const auto& [name, value] : row.values) {
    auto it = params.find(name);
    if (it == params.end() || !it->is_number() || it->get<double>() != value) return false;
  }
  return true;
}

}  // namespace

std::string spec_hash(const nlohmann::json& spec) {
  return fingerprint_hex(spec.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::string checkpoint_record_line(std::size_t row_index, const ParamRow& params, const Evaluation& result,
                                   const std::string& spec_hash, double wall_s) {
  nlohmann::ordered_json line;
  line["row_index"] = row_index;
  line["params"] = params.to_json();
  // json and ordered_json are distinct types; a text round trip converts exactly.
  line["result"] = nlohmann::ordered_json::parse(
      to_json(result).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  if (wall_s >= 0.0) line["wall_s"] = std::round(wall_s * 1e4) / 1e4;  // 0.1 ms is plenty
  return line_with_check(dump_lenient(line), spec_hash);
}

CheckpointContents load_checkpoint(const std::string& path, const std::string& expected_hash,
                                   const std::vector<ParamRow>* rows, const RunIdentity& identity,
                                   const RecordCheck& check) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io_error("cannot open checkpoint", path);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();

  CheckpointContents out;
  std::size_t pos = 0, line_no = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // Only the final line can lack its newline: the run died while writing it.
      out.warnings.push_back("checkpoint '" + path + "': ignoring truncated last line (" +
                             std::to_string(text.size() - pos) + " bytes); that row will be redone");
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    ++line_no;
    pos = nl + 1;
    out.valid_bytes = pos;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = "checkpoint '" + path + "' line " + std::to_string(line_no) + ": ";
    // A bad line is an input error (ConfigError, exit 2), named by file and line.
    auto refuse = [&](const std::string& what) -> void {
      throw ConfigError(path, "line " + std::to_string(line_no), what);
    };

    nlohmann::json j;
    try {
      j = parse_json_text(line, path);  // strict, and no deeper than kMaxJsonDepth
    } catch (const ConfigError& e) {
      refuse(std::string("corrupt (") + e.what() + ")");
    }
    if (!have_header) {
      if (!j.is_object() || j.value("checkpoint", std::string()) != kMagic)
        refuse("not a walker-search checkpoint header");
      if (!j["version"].is_number_integer() || j["version"].get<long long>() != kVersion)
        refuse("unsupported checkpoint version " + describe_json_value(j["version"]) + " (this walker writes version " +
               std::to_string(kVersion) + ")");

      // The parts first: "made with another gait" says more than a hash.
      std::string differs;
      const nlohmann::json saved = j.value("identity", nlohmann::json::object());
      for (const auto& [part, value] : identity) {
        const std::string old = saved.is_object() ? saved.value(part, std::string("(none)")) : "(none)";
        if (old != value) differs += (differs.empty() ? "" : ", ") + part + " (checkpoint " + old + ", now " + value + ")";
      }
      if (saved.is_object())
        for (const auto& [part, value] : saved.items())
          if (!identity.count(part) && !identity.empty()) differs += (differs.empty() ? "" : ", ") + part + " (only in the checkpoint)";
      if (!differs.empty())
        throw ConfigError(path, "", "checkpoint made by a different run: " + differs +
                                        "; use another checkpoint path, or delete the file to start over");
      const std::string hash = j.value("spec_hash", std::string());
      if (hash != expected_hash)
        throw ConfigError(path, "", "checkpoint of a different spec (its spec hash is " + hash +
                                 ", this run's is " + expected_hash +
                                 "); use another checkpoint path, or delete the file to start over");
      // After the identity and the hash, whose messages say more about a genuine other run's file.
      if (rows && (!j.contains("rows") || !j["rows"].is_number_unsigned() || j["rows"].get<std::size_t>() != rows->size()))
        refuse("the header claims " + json_excerpt(j.value("rows", nlohmann::json())) + " rows, this run has " +
               std::to_string(rows->size()));
      if (line_check(line, "") != LineCheck::ok)
        refuse("the header fails its integrity check (edited by hand?); delete the file to start over");
      have_header = true;
      continue;
    }
    std::size_t index = 0;
    Evaluation e;
    try {
      if (!j.is_object()) throw std::runtime_error("a record must be an object");
      // get<size_t>() would turn -1 into 18446744073709551615.
      if (!j.at("row_index").is_number_unsigned())
        throw std::runtime_error("row_index " + json_excerpt(j.at("row_index")) +
                                 " is not a row index (a whole number >= 0)");
      index = j.at("row_index").get<std::size_t>();
      if (!j.contains("params")) throw std::runtime_error("the record has no \"params\"");
      e = evaluation_from_json(j.at("result"));
      if (check) check(index, e);
      if (rows) {
        if (index >= rows->size())
          throw std::runtime_error("row_index " + std::to_string(index) + " is beyond this run's " +
                                   std::to_string(rows->size()) + " rows");
        if (!params_match(j.at("params"), (*rows)[index]))
          throw std::runtime_error("params of row " + std::to_string(index) + " differ from this run's row " +
                                   std::to_string(index) + ": " + json_excerpt(j.at("params"), 200));
      }
    } catch (const nlohmann::json::exception& ex) {
      refuse(std::string("bad record (") + ex.what() + ")");
    } catch (const std::runtime_error& ex) {
      refuse(ex.what());
    }
    // Last, so that a broken field is named as such: a record whose text is not what this run wrote.
    const LineCheck verdict = line_check(line, expected_hash);
    if (verdict == LineCheck::absent)
      refuse("the record has no integrity check (not a line this walker wrote); delete the file to start over");
    if (verdict == LineCheck::fails)
      refuse("the record fails its integrity check: edited by hand, or a line of another run's checkpoint; "
             "delete the file to start over");
    if (!out.finished.emplace(index, std::move(e)).second)
      out.warnings.push_back(where + "row " + std::to_string(index) + " appears again; keeping the first record");
    else
      out.lines.emplace(index, line + "\n");
  }
  // A file that holds no complete header yet is treated as empty (valid_bytes 0).
  if (!have_header) out.valid_bytes = 0;
  return out;
}

nlohmann::json read_checkpoint_header(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw std::runtime_error("'" + path + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io_error("cannot open checkpoint", path);
  std::string line;
  if (!std::getline(in, line) || in.eof()) throw std::runtime_error("checkpoint '" + path + "' has no complete header line");
  nlohmann::json j;
  try {
    j = parse_json_text(line, path);
  } catch (const ConfigError& e) {
    throw std::runtime_error("checkpoint '" + path + "' line 1: corrupt (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("checkpoint", std::string()) != kMagic)
    throw std::runtime_error("'" + path + "' is not a walker-search checkpoint");
  if (!j["version"].is_number_integer() || j["version"].get<long long>() != kVersion)
    throw std::runtime_error("checkpoint '" + path + "' line 1: unsupported checkpoint version " + describe_json_value(j["version"]));
  if (line_check(line, "") != LineCheck::ok)
    throw std::runtime_error("checkpoint '" + path + "' line 1: the header fails its integrity check (edited by hand?)");
  return j;
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::lock(const std::string& path) {
  // Never through a link, never a FIFO (O_NONBLOCK: opening one would wait for a reader), never
  // truncated before the lock is ours.
  const int flags = O_WRONLY | O_APPEND | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC;
  bool created = true;
  int fd = ::open(path.c_str(), flags | O_CREAT | O_EXCL, 0644);
  if (fd < 0 && errno == EEXIST) {
    created = false;
    fd = ::open(path.c_str(), flags);
  }
  if (fd < 0) {
    if (errno == ELOOP || errno == ENXIO || errno == EISDIR)
      throw ConfigError(path, "", "the checkpoint path is not a regular file (a link, a FIFO, a folder); remove it or use another --out");
    throw io_error("cannot open checkpoint", path);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ConfigError(path, "", "the checkpoint path is not a regular file (a device?); remove it or use another --out");
  }
  ::fcntl(fd, F_SETFL, O_WRONLY | O_APPEND);  // blocking writes again
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (created) ::unlink(path.c_str());
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw ConfigError(path, "", "another walker process is writing this checkpoint (it holds its lock); wait for it to "
                                  "end, or give this run another --out");
    errno = err;
    throw io_error("cannot lock checkpoint", path);
  }
  return std::unique_ptr<CheckpointWriter>(new CheckpointWriter(path, fd));
}

void CheckpointWriter::start_new(const std::string& spec_hash, const RunIdentity& identity, const nlohmann::json& extra) {
  if (::ftruncate(fd_, 0) != 0) throw io_error("cannot truncate checkpoint", path_);
  spec_hash_ = spec_hash;
  write_line(header_line(spec_hash, identity, extra));
}

void CheckpointWriter::continue_after(std::uint64_t valid_bytes, const std::string& spec_hash, const RunIdentity& identity,
                                      const nlohmann::json& extra) {
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0) throw io_error("cannot truncate checkpoint", path_);
  spec_hash_ = spec_hash;
  if (valid_bytes == 0) write_line(header_line(spec_hash, identity, extra));
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::create(const std::string& path, const std::string& spec_hash,
                                                           const RunIdentity& identity, const nlohmann::json& extra) {
  std::unique_ptr<CheckpointWriter> w = lock(path);
  w->start_new(spec_hash, identity, extra);
  return w;
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::resume(const std::string& path, const std::string& spec_hash,
                                                           std::uint64_t valid_bytes, const RunIdentity& identity,
                                                           const nlohmann::json& extra) {
  std::unique_ptr<CheckpointWriter> w = lock(path);
  w->continue_after(valid_bytes, spec_hash, identity, extra);
  return w;
}

CheckpointWriter::~CheckpointWriter() { ::close(fd_); }  // closing releases the lock

void CheckpointWriter::append(std::size_t row_index, const ParamRow& params, const Evaluation& result, double wall_s) {
  const std::string line = checkpoint_record_line(row_index, params, result, spec_hash_, wall_s);
  std::lock_guard<std::mutex> lock(mutex_);
  write_line(line);
}

void CheckpointWriter::append_line(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  write_line(line);
}

void CheckpointWriter::write_line(const std::string& line) {
  // One write() for the whole line; the loop only matters on a short write
  // (disk nearly full), which the loader then sees as a truncated line.
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error("cannot write checkpoint", path_);
    }
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace walker
