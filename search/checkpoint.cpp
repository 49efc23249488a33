#include "search/checkpoint.hpp"

#include "core/config_reader.hpp"
#include "core/fingerprint.hpp"
#include "core/json_text.hpp"

#include <fcntl.h>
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
constexpr int kVersion = 2;

std::runtime_error io_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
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
    for (const auto& [k, v] : extra.items()) h[k] = nlohmann::ordered_json::parse(v.dump());
  return dump_lenient(h) + "\n";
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
                                   double wall_s) {
  nlohmann::ordered_json line;
  line["row_index"] = row_index;
  line["params"] = params.to_json();
  // json and ordered_json are distinct types; a text round trip converts exactly.
  line["result"] = nlohmann::ordered_json::parse(
      to_json(result).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  if (wall_s >= 0.0) line["wall_s"] = std::round(wall_s * 1e4) / 1e4;  // 0.1 ms is plenty
  return dump_lenient(line) + "\n";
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
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      refuse(std::string("corrupt (") + e.what() + ")");
    }
    if (!have_header) {
      if (!j.is_object() || j.value("checkpoint", std::string()) != kMagic)
        refuse("not a walker-search checkpoint header");
      if (j.value("version", 0) != kVersion)
        refuse("unsupported checkpoint version " + j.value("version", nlohmann::json()).dump());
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
      have_header = true;
      continue;
    }
    std::size_t index = 0;
    Evaluation e;
    try {
      if (!j.is_object()) throw std::runtime_error("a record must be an object");
      // get<size_t>() would turn -1 into 18446744073709551615.
      if (!j.at("row_index").is_number_unsigned())
        throw std::runtime_error("row_index " + j.at("row_index").dump() + " is not a row index (a whole number >= 0)");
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
                                   std::to_string(index) + ": " + j.at("params").dump());
      }
    } catch (const nlohmann::json::exception& ex) {
      refuse(std::string("bad record (") + ex.what() + ")");
    } catch (const std::runtime_error& ex) {
      refuse(ex.what());
    }
    if (!out.finished.emplace(index, std::move(e)).second)
      out.warnings.push_back(where + "row " + std::to_string(index) + " appears again; keeping the first record");
  }
  // A file that holds no complete header yet is treated as empty (valid_bytes 0).
  if (!have_header) out.valid_bytes = 0;
  return out;
}

nlohmann::json read_checkpoint_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io_error("cannot open checkpoint", path);
  std::string line;
  if (!std::getline(in, line) || in.eof()) throw std::runtime_error("checkpoint '" + path + "' has no complete header line");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("checkpoint '" + path + "' line 1: corrupt (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("checkpoint", std::string()) != kMagic)
    throw std::runtime_error("'" + path + "' is not a walker-search checkpoint");
  return j;
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::create(const std::string& path, const std::string& spec_hash,
                                                           const RunIdentity& identity, const nlohmann::json& extra) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw io_error("cannot create checkpoint", path);
  std::unique_ptr<CheckpointWriter> w(new CheckpointWriter(path, fd));
  w->write_line(header_line(spec_hash, identity, extra));
  return w;
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::resume(const std::string& path, const std::string& spec_hash,
                                                           std::uint64_t valid_bytes, const RunIdentity& identity,
                                                           const nlohmann::json& extra) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw io_error("cannot open checkpoint", path);
  std::unique_ptr<CheckpointWriter> w(new CheckpointWriter(path, fd));
  if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0) throw io_error("cannot truncate checkpoint", path);
  if (valid_bytes == 0) w->write_line(header_line(spec_hash, identity, extra));
  return w;
}

CheckpointWriter::~CheckpointWriter() { ::close(fd_); }

void CheckpointWriter::append(std::size_t row_index, const ParamRow& params, const Evaluation& result, double wall_s) {
  const std::string line = checkpoint_record_line(row_index, params, result, wall_s);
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
