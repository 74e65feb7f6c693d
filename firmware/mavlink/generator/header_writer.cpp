// Emits the C++ dialect header: enums, message structs with pack/unpack, and the message table.
#include "header_writer.hpp"

#include <cctype>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace driftless::mavgen {
namespace {

std::string camel_case(const std::string& upper_snake) {
  std::string out;
  bool capitalise = true;
  for (const char c : upper_snake) {
    if (c == '_') {
      capitalise = true;
      continue;
    }
    const auto uc = static_cast<unsigned char>(c);
    out.push_back(static_cast<char>(capitalise ? std::toupper(uc) : std::tolower(uc)));
    capitalise = false;
  }
  return out;
}

std::string lower(const std::string& text) {
  std::string out;
  for (const char c : text) out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return out;
}

bool is_cpp_keyword(const std::string& name) {
  static const std::set<std::string> keywords{
      "alignas", "alignof", "and", "auto", "bool", "break", "case", "catch", "char", "class", "const",
      "constexpr", "continue", "default", "delete", "do", "double", "else", "enum", "explicit", "export",
      "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable",
      "namespace", "new", "not", "operator", "or", "private", "protected", "public", "register", "return",
      "short", "signed", "sizeof", "static", "struct", "switch", "template", "this", "throw", "true", "try",
      "typedef", "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "while", "xor"};
  return keywords.count(name) != 0;
}

std::string member_name(const std::string& xml_name) {
  return is_cpp_keyword(xml_name) ? xml_name + "_" : xml_name;
}

bool usable_enumerator(const std::string& name) {
  return !name.empty() && std::isdigit(static_cast<unsigned char>(name.front())) == 0 && !is_cpp_keyword(name);
}

// Enumerators drop the prefix every entry shares (up to an underscore), so MAV_RESULT_ACCEPTED
// becomes MavResult::accepted and HIGHRES_IMU_UPDATED_XACC becomes HighresImuUpdatedFlags::xacc.
// If stripping would leave an empty, numeric or keyword name, the full lower-case name is kept.
std::vector<std::string> enumerator_names(const ResolvedEnum& e) {
  std::vector<std::string> names;
  for (const ResolvedEntry& entry : e.entries) names.push_back(entry.def->name);
  if (names.empty()) return names;
  std::string prefix = names.size() == 1 ? e.def->name + "_" : names.front();
  for (const std::string& name : names) {
    std::size_t common = 0;
    while (common < prefix.size() && common < name.size() && prefix[common] == name[common]) ++common;
    prefix.resize(common);
  }
  prefix.resize(prefix.rfind('_') == std::string::npos ? 0 : prefix.rfind('_') + 1);
  std::vector<std::string> stripped;
  for (const std::string& name : names) {
    const std::string candidate = lower(name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name);
    if (!usable_enumerator(candidate)) {
      std::vector<std::string> full;
      for (const std::string& n : names) full.push_back(lower(n));
      return full;
    }
    stripped.push_back(candidate);
  }
  return stripped;
}

std::string unsigned_type(std::size_t bytes) {
  return "std::uint" + std::to_string(bytes * 8) + "_t";
}

void write_comment(std::ostream& out, const std::string& indent, const std::string& text) {
  if (text.empty()) return;
  // Wrap at about 100 columns so the generated header stays readable.
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + word.size() + indent.size() > 96) {
      out << indent << "// " << line << "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out << indent << "// " << line << "\n";
}

void write_enum(std::ostream& out, const ResolvedEnum& e) {
  write_comment(out, "", e.def->description + (e.def->is_bitmask ? " (bitmask)" : ""));
  out << "enum class " << camel_case(e.def->name) << " : " << unsigned_type(e.underlying_size) << " {\n";
  const std::vector<std::string> names = enumerator_names(e);
  for (std::size_t i = 0; i < e.entries.size(); ++i) {
    write_comment(out, "  ", e.entries[i].def->description);
    out << "  " << names[i] << " = " << e.entries[i].value << "U,\n";
  }
  out << "};\n\n";
}

std::string field_cpp_type(const WireField& f) {
  if (f.def->array_length == 0) return f.cpp_element_type;
  return "std::array<" + f.cpp_element_type + ", " + std::to_string(f.def->array_length) + ">";
}

void write_field_declaration(std::ostream& out, const WireField& f, unsigned mavlink_version) {
  std::string note = f.def->description;
  if (!f.def->units.empty()) note += " [" + f.def->units + "]";
  if (!f.def->enum_name.empty()) note += " (enum " + f.def->enum_name + ")";
  if (f.def->is_extension) note += " (MAVLink 2 extension)";
  write_comment(out, "  ", note);
  out << "  " << field_cpp_type(f) << " " << member_name(f.def->name);
  if (f.def->is_mavlink_version) {
    out << "{" << mavlink_version << "};\n";
  } else {
    out << "{};\n";
  }
}

void write_pack(std::ostream& out, const MessageLayout& m) {
  out << "  // Writes every field in wire order (no truncation; the encoder trims trailing zeros).\n";
  out << "  void pack(PayloadBuffer& out) const {\n";
  for (const WireField& f : m.wire_order) {
    const std::string name = member_name(f.def->name);
    if (f.def->array_length == 0) {
      out << "    wire::put_le(out, " << f.offset << ", " << name << ");\n";
    } else {
      out << "    for (std::size_t i = 0; i < " << f.def->array_length << "; ++i) wire::put_le(out, " << f.offset
          << " + " << f.element_size << " * i, " << name << "[i]);\n";
    }
  }
  out << "  }\n\n";
}

void write_unpack(std::ostream& out, const MessageLayout& m, const std::string& struct_name) {
  out << "  // Reads a zero-extended payload (Frame::payload is one).\n";
  out << "  [[nodiscard]] static " << struct_name << " unpack(const PayloadBuffer& in) {\n";
  out << "    " << struct_name << " m;\n";
  for (const WireField& f : m.wire_order) {
    const std::string name = member_name(f.def->name);
    if (f.def->array_length == 0) {
      out << "    m." << name << " = wire::get_le<" << f.cpp_element_type << ">(in, " << f.offset << ");\n";
    } else {
      out << "    for (std::size_t i = 0; i < " << f.def->array_length << "; ++i) m." << name << "[i] = wire::get_le<"
          << f.cpp_element_type << ">(in, " << f.offset << " + " << f.element_size << " * i);\n";
    }
  }
  out << "    return m;\n  }\n";
}

void write_message(std::ostream& out, const MessageLayout& m, unsigned mavlink_version) {
  const std::string struct_name = camel_case(m.def->name);
  write_comment(out, "", m.def->description);
  out << "struct " << struct_name << " {\n";
  out << "  static constexpr MessageInfo info{" << m.def->id << "U, \"" << m.def->name << "\", "
      << static_cast<unsigned>(m.crc_extra) << ", " << m.min_payload_length << ", " << m.max_payload_length << "};\n";
  out << "  // Base fields in wire order, as they enter CRC_EXTRA.\n";
  out << "  static constexpr std::array<FieldSignature, " << m.base_field_count << "> crc_fields{{\n";
  for (std::size_t i = 0; i < m.base_field_count; ++i) {
    const FieldDef& f = *m.wire_order[i].def;
    out << "      {\"" << f.base_type << "\", \"" << f.name << "\", " << f.array_length << "},\n";
  }
  out << "  }};\n";
  out << "  // Every field name in wire order, extensions last.\n";
  out << "  static constexpr std::array<std::string_view, " << m.wire_order.size() << "> wire_order{{\n";
  for (const WireField& f : m.wire_order) out << "      \"" << f.def->name << "\",\n";
  out << "  }};\n\n";

  // Declarations follow the XML order so aggregate initialisation reads like the definition.
  for (const FieldDef& def : m.def->fields) {
    for (const WireField& f : m.wire_order) {
      if (f.def == &def) write_field_declaration(out, f, mavlink_version);
    }
  }
  out << "\n";
  write_pack(out, m);
  write_unpack(out, m, struct_name);
  out << "\n  bool operator==(const " << struct_name << "&) const = default;\n";
  out << "};\n";
  out << "static_assert(compute_crc_extra(" << struct_name << "::info.name, " << struct_name
      << "::crc_fields) == " << struct_name << "::info.crc_extra);\n\n";
}

}  // namespace

void write_header(std::ostream& out, const Layout& layout, const std::vector<std::string>& sources) {
  out << "#pragma once\n";
  out << "// Generated by driftless_mavgen from the MAVLink XML definitions below. Do not edit.\n";
  for (const std::string& source : sources) out << "//   " << source << "\n";
  out << "#include <array>\n#include <cstddef>\n#include <cstdint>\n#include <string_view>\n#include <tuple>\n\n";
  out << "#include \"driftless/mavlink/crc.hpp\"\n";
  out << "#include \"driftless/mavlink/message_info.hpp\"\n";
  out << "#include \"driftless/mavlink/wire.hpp\"\n\n";
  out << "namespace driftless::mav {\n\n";
  out << "// Dialect <version>; HEARTBEAT.mavlink_version defaults to it.\n";
  out << "inline constexpr std::uint8_t dialect_version = " << layout.mavlink_version << ";\n\n";
  for (const ResolvedEnum& e : layout.enums) write_enum(out, e);
  out << "namespace msg {\n\n";
  for (const MessageLayout& m : layout.messages) write_message(out, m, layout.mavlink_version);
  out << "// Every message of the dialect, in id order.\n";
  out << "using All = std::tuple<";
  for (std::size_t i = 0; i < layout.messages.size(); ++i) {
    out << (i == 0 ? "" : ", ") << camel_case(layout.messages[i].def->name);
  }
  out << ">;\n\n}  // namespace msg\n\n";
  out << "// Framing information for every message, sorted by id (for find_message).\n";
  out << "inline constexpr std::array<MessageInfo, " << layout.messages.size() << "> dialect_messages{{\n";
  for (const MessageLayout& m : layout.messages) out << "    msg::" << camel_case(m.def->name) << "::info,\n";
  out << "}};\n\n}  // namespace driftless::mav\n";
}

}  // namespace driftless::mavgen
