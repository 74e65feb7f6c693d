#pragma once
// In-memory form of MAVLink XML message definitions, as read (before layout).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace driftless::mavgen {

struct FieldDef {
  std::string type_text;       // as written, e.g. "float[3]" or "uint8_t_mavlink_version"
  std::string base_type;       // element type, e.g. "float"; the magic version type maps to "uint8_t"
  bool is_mavlink_version = false;
  unsigned array_length = 0;   // 0 for a scalar
  std::string name;
  std::string enum_name;
  std::string units;
  std::string description;
  bool is_extension = false;
  std::string origin;          // "file:line" for error messages
};

struct MessageDef {
  std::uint32_t id = 0;
  std::string name;
  std::string description;
  std::vector<FieldDef> fields;
  std::string origin;
};

struct EnumEntryDef {
  std::string name;
  std::optional<std::uint64_t> value;  // absent: previous entry + 1, as pymavlink does
  std::string description;
  std::string origin;
};

struct EnumDef {
  std::string name;
  std::string description;
  bool is_bitmask = false;
  std::vector<EnumEntryDef> entries;
};

struct Definitions {
  std::vector<MessageDef> messages;
  std::vector<EnumDef> enums;           // same-named enums from several files are merged
  std::optional<unsigned> version;      // <version> of the top file, else of the first include
  std::vector<std::string> files_read;  // in reading order
};

// Options for reading: where to find an <include>d file. An include whose name is a key of
// include_overrides is read from the mapped path; otherwise it is resolved next to the file that
// includes it.
struct ReadOptions {
  std::map<std::string, std::string> include_overrides;
};

// Reads a dialect file and everything it includes. Throws std::runtime_error with a
// "file:line: reason" message on malformed XML or definitions.
Definitions read_definitions(const std::string& top_file, const ReadOptions& options);

}  // namespace driftless::mavgen
