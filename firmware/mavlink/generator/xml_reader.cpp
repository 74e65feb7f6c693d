// Reads MAVLink XML definition files with expat into Definitions.
#include <expat.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "definitions.hpp"

namespace driftless::mavgen {
namespace {

std::string attribute(const XML_Char** attributes, std::string_view key) {
  for (std::size_t i = 0; attributes[i] != nullptr; i += 2) {
    if (key == attributes[i]) return attributes[i + 1];
  }
  return {};
}

std::string collapse_whitespace(const std::string& text) {
  std::string out;
  bool pending_space = false;
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out.push_back(' ');
    pending_space = false;
    out.push_back(c);
  }
  return out;
}

std::uint64_t parse_unsigned(const std::string& text, const std::string& origin, const char* what) {
  if (text.empty()) throw std::runtime_error(origin + ": empty " + what);
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 0);  // accepts 0x.. as well
  if (errno != 0 || end == text.c_str() || *end != '\0' || text[0] == '-') {
    throw std::runtime_error(origin + ": " + what + " '" + text + "' is not an unsigned integer");
  }
  return value;
}

// Splits "float[3]" into base type and length; maps the HEARTBEAT magic type.
void parse_field_type(FieldDef& field) {
  std::string type = field.type_text;
  const auto bracket = type.find('[');
  if (bracket != std::string::npos) {
    if (type.back() != ']') throw std::runtime_error(field.origin + ": malformed array type '" + type + "'");
    const std::string length_text = type.substr(bracket + 1, type.size() - bracket - 2);
    const std::uint64_t length = parse_unsigned(length_text, field.origin, "array length");
    if (length == 0 || length > 255) {
      throw std::runtime_error(field.origin + ": array length " + length_text + " out of range 1..255");
    }
    field.array_length = static_cast<unsigned>(length);
    type = type.substr(0, bracket);
  }
  if (type == "uint8_t_mavlink_version") {
    field.is_mavlink_version = true;
    type = "uint8_t";
  }
  field.base_type = type;
}

class FileReader {
 public:
  FileReader(std::string path, Definitions& out) : path_(std::move(path)), out_(out) {}

  // Parses the file; returns the include names in the order they appear.
  std::vector<std::string> parse() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error(path_ + ": cannot open");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();

    XML_Parser parser = XML_ParserCreate(nullptr);
    if (parser == nullptr) throw std::runtime_error("expat: out of memory");
    parser_ = parser;
    XML_SetUserData(parser, this);
    XML_SetElementHandler(parser, &FileReader::on_start, &FileReader::on_end);
    XML_SetCharacterDataHandler(parser, &FileReader::on_text);
    const auto status = XML_Parse(parser, text.data(), static_cast<int>(text.size()), XML_TRUE);
    std::string failure;
    if (status != XML_STATUS_OK) {
      failure = path_ + ":" + std::to_string(XML_GetCurrentLineNumber(parser)) + ": " +
                XML_ErrorString(XML_GetErrorCode(parser));
    } else if (!error_.empty()) {
      failure = error_;
    }
    XML_ParserFree(parser);
    if (!failure.empty()) throw std::runtime_error(failure);
    return includes_;
  }

  [[nodiscard]] const std::vector<unsigned>& versions_seen() const { return versions_seen_; }

 private:
  static void XMLCALL on_start(void* self, const XML_Char* name, const XML_Char** attributes) {
    static_cast<FileReader*>(self)->start(name, attributes);
  }
  static void XMLCALL on_end(void* self, const XML_Char* name) { static_cast<FileReader*>(self)->end(name); }
  static void XMLCALL on_text(void* self, const XML_Char* text, int length) {
    static_cast<FileReader*>(self)->text_.append(text, static_cast<std::size_t>(length));
  }

  std::string origin() const {
    return path_ + ":" + std::to_string(XML_GetCurrentLineNumber(parser_));
  }
  std::string parent() const { return stack_.size() >= 2 ? stack_[stack_.size() - 2] : std::string{}; }

  // Errors inside callbacks are recorded and the parse stopped, so no exception crosses expat.
  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
    XML_StopParser(parser_, XML_FALSE);
  }

  void start(const std::string& name, const XML_Char** attributes) {
    stack_.push_back(name);
    text_.clear();
    try {
      if (name == "message" && parent() == "messages") {
        MessageDef message;
        message.origin = origin();
        const std::uint64_t id = parse_unsigned(attribute(attributes, "id"), message.origin, "message id");
        if (id > 0xFFFFFF) throw std::runtime_error(message.origin + ": message id exceeds 24 bits");
        message.id = static_cast<std::uint32_t>(id);
        message.name = attribute(attributes, "name");
        out_.messages.push_back(std::move(message));
        in_extensions_ = false;
      } else if (name == "extensions" && parent() == "message") {
        in_extensions_ = true;
      } else if (name == "field" && parent() == "message") {
        FieldDef field;
        field.origin = origin();
        field.type_text = attribute(attributes, "type");
        field.name = attribute(attributes, "name");
        field.enum_name = attribute(attributes, "enum");
        field.units = attribute(attributes, "units");
        field.is_extension = in_extensions_;
        parse_field_type(field);
        out_.messages.back().fields.push_back(std::move(field));
      } else if (name == "enum" && parent() == "enums") {
        current_enum_ = &find_or_add_enum(attribute(attributes, "name"));
        if (attribute(attributes, "bitmask") == "true") current_enum_->is_bitmask = true;
      } else if (name == "entry" && parent() == "enum") {
        EnumEntryDef entry;
        entry.origin = origin();
        entry.name = attribute(attributes, "name");
        const std::string value = attribute(attributes, "value");
        if (!value.empty()) entry.value = parse_unsigned(value, entry.origin, "enum value");
        current_enum_->entries.push_back(std::move(entry));
      }
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }

  void end(const std::string& name) {
    if (!error_.empty()) {
      stack_.pop_back();
      return;
    }
    const std::string text = collapse_whitespace(text_);
    text_.clear();
    const std::string up = parent();
    if (name == "include" && up == "mavlink") {
      includes_.push_back(text);
    } else if (name == "version" && up == "mavlink") {
      try {
        versions_seen_.push_back(static_cast<unsigned>(parse_unsigned(text, origin(), "version")));
      } catch (const std::exception& e) {
        fail(e.what());
      }
    } else if (name == "description") {
      if (up == "message" && !out_.messages.empty()) out_.messages.back().description = text;
      if (up == "enum" && current_enum_ != nullptr) current_enum_->description = text;
      if (up == "entry" && current_enum_ != nullptr) current_enum_->entries.back().description = text;
    } else if (name == "field" && up == "message") {
      out_.messages.back().fields.back().description = text;
    } else if (name == "enum") {
      current_enum_ = nullptr;
    }
    stack_.pop_back();
  }

  EnumDef& find_or_add_enum(const std::string& name) {
    for (EnumDef& e : out_.enums) {
      if (e.name == name) return e;
    }
    out_.enums.push_back(EnumDef{name, {}, false, {}});
    return out_.enums.back();
  }

  std::string path_;
  Definitions& out_;
  XML_Parser parser_ = nullptr;
  std::vector<std::string> stack_;
  std::string text_;
  std::string error_;
  std::vector<std::string> includes_;
  EnumDef* current_enum_ = nullptr;
  bool in_extensions_ = false;
  std::vector<unsigned> versions_seen_;
};

void read_recursive(const std::filesystem::path& file, const ReadOptions& options, Definitions& out,
                    std::set<std::filesystem::path>& visited, bool is_top) {
  const auto canonical = std::filesystem::weakly_canonical(file);
  if (!visited.insert(canonical).second) return;  // diamond includes are read once
  out.files_read.push_back(file.string());
  FileReader reader(file.string(), out);
  const std::vector<std::string> includes = reader.parse();
  if (!reader.versions_seen().empty() && (is_top || !out.version)) out.version = reader.versions_seen().front();
  for (const std::string& include : includes) {
    const auto override_it = options.include_overrides.find(include);
    const std::filesystem::path target = override_it != options.include_overrides.end()
                                             ? std::filesystem::path(override_it->second)
                                             : file.parent_path() / include;
    if (!std::filesystem::exists(target)) {
      throw std::runtime_error(file.string() + ": included file '" + include + "' not found at " + target.string());
    }
    read_recursive(target, options, out, visited, false);
  }
}

}  // namespace

Definitions read_definitions(const std::string& top_file, const ReadOptions& options) {
  Definitions out;
  std::set<std::filesystem::path> visited;
  read_recursive(top_file, options, out, visited, true);
  return out;
}

}  // namespace driftless::mavgen
