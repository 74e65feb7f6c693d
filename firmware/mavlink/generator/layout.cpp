// Field ordering and sizes as the MAVLink serialization spec defines them.
#include "layout.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "driftless/mavlink/crc.hpp"

namespace driftless::mavgen {
namespace {

struct TypeInfo {
  std::size_t size;
  const char* cpp;
};

const std::map<std::string, TypeInfo>& type_table() {
  static const std::map<std::string, TypeInfo> table{
      {"char", {1, "char"}},          {"uint8_t", {1, "std::uint8_t"}},   {"int8_t", {1, "std::int8_t"}},
      {"uint16_t", {2, "std::uint16_t"}}, {"int16_t", {2, "std::int16_t"}}, {"uint32_t", {4, "std::uint32_t"}},
      {"int32_t", {4, "std::int32_t"}},   {"float", {4, "float"}},          {"uint64_t", {8, "std::uint64_t"}},
      {"int64_t", {8, "std::int64_t"}},   {"double", {8, "double"}},
  };
  return table;
}

MessageLayout layout_message(const MessageDef& message) {
  if (message.name.empty()) throw std::runtime_error(message.origin + ": message without a name");
  if (message.fields.empty()) throw std::runtime_error(message.origin + ": " + message.name + " has no fields");
  std::set<std::string> names;
  std::vector<WireField> base;
  std::vector<WireField> extensions;
  for (const FieldDef& field : message.fields) {
    if (field.name.empty()) throw std::runtime_error(field.origin + ": field without a name");
    if (!names.insert(field.name).second) {
      throw std::runtime_error(field.origin + ": duplicate field '" + field.name + "' in " + message.name);
    }
    const auto type = type_table().find(field.base_type);
    if (type == type_table().end()) {
      throw std::runtime_error(field.origin + ": unknown field type '" + field.type_text + "'");
    }
    if (!field.is_extension && !extensions.empty()) {
      throw std::runtime_error(field.origin + ": base field after <extensions/> in " + message.name);
    }
    WireField wire{&field, type->second.size, 0, type->second.cpp};
    (field.is_extension ? extensions : base).push_back(wire);
  }
  // Largest element first; stable so equal sizes keep their XML order. Arrays sort by element type.
  std::stable_sort(base.begin(), base.end(),
                   [](const WireField& a, const WireField& b) { return a.element_size > b.element_size; });

  // Initialised from `base`, not assigned: see the GCC 12 aarch64 -Wnull-dereference note in csv_reader.cpp.
  MessageLayout layout{&message, base, base.size(), 0, 0, 0};
  layout.wire_order.insert(layout.wire_order.end(), extensions.begin(), extensions.end());
  std::size_t offset = 0;
  for (std::size_t i = 0; i < layout.wire_order.size(); ++i) {
    layout.wire_order[i].offset = offset;
    offset += layout.wire_order[i].wire_length();
    if (i + 1 == base.size()) layout.min_payload_length = offset;
  }
  layout.max_payload_length = offset;
  if (layout.max_payload_length > 255) {
    throw std::runtime_error(message.origin + ": " + message.name + " payload is " +
                             std::to_string(layout.max_payload_length) + " bytes, more than 255");
  }

  std::vector<mav::FieldSignature> signature;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const FieldDef& f = *layout.wire_order[i].def;
    signature.push_back({f.base_type, f.name, static_cast<std::uint8_t>(f.array_length)});
  }
  layout.crc_extra = mav::compute_crc_extra(message.name, signature);
  return layout;
}

ResolvedEnum resolve_enum(const EnumDef& def) {
  ResolvedEnum resolved{&def, {}, 1};
  std::set<std::string> names;
  std::uint64_t next = 0;
  std::uint64_t max_value = 0;
  for (const EnumEntryDef& entry : def.entries) {
    if (!names.insert(entry.name).second) {
      throw std::runtime_error(entry.origin + ": duplicate entry '" + entry.name + "' in enum " + def.name);
    }
    const std::uint64_t value = entry.value.value_or(next);
    next = value + 1;
    max_value = std::max(max_value, value);
    resolved.entries.push_back({&entry, value});
  }
  resolved.underlying_size = max_value <= 0xFF ? 1 : max_value <= 0xFFFF ? 2 : max_value <= 0xFFFFFFFF ? 4 : 8;
  return resolved;
}

}  // namespace

Layout compute_layout(const Definitions& definitions) {
  Layout layout{{}, {}, definitions.version.value_or(0)};
  std::map<std::uint32_t, const MessageDef*> by_id;
  std::map<std::string, const MessageDef*> by_name;
  for (const MessageDef& message : definitions.messages) {
    if (const auto [it, inserted] = by_id.emplace(message.id, &message); !inserted) {
      throw std::runtime_error(message.origin + ": message id " + std::to_string(message.id) + " (" + message.name +
                               ") already used by " + it->second->name + " at " + it->second->origin);
    }
    if (const auto [it, inserted] = by_name.emplace(message.name, &message); !inserted) {
      throw std::runtime_error(message.origin + ": message name " + message.name + " already defined at " +
                               it->second->origin);
    }
    layout.messages.push_back(layout_message(message));
  }
  std::sort(layout.messages.begin(), layout.messages.end(),
            [](const MessageLayout& a, const MessageLayout& b) { return a.def->id < b.def->id; });
  for (const EnumDef& e : definitions.enums) layout.enums.push_back(resolve_enum(e));
  std::sort(layout.enums.begin(), layout.enums.end(),
            [](const ResolvedEnum& a, const ResolvedEnum& b) { return a.def->name < b.def->name; });
  return layout;
}

}  // namespace driftless::mavgen
