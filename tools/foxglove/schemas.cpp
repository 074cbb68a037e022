#include "tools/foxglove/schemas.hpp"

namespace orchard::foxglove {
namespace {

using nlohmann::json;

json object(std::string title, json properties) {
  return {{"title", std::move(title)}, {"type", "object"}, {"properties", std::move(properties)}};
}
json number() { return {{"type", "number"}}; }
json integer() { return {{"type", "integer"}}; }
json uint() { return {{"type", "integer"}, {"minimum", 0}}; }
json string() { return {{"type", "string"}}; }
json boolean() { return {{"type", "boolean"}}; }
json bytes() { return {{"type", "string"}, {"contentEncoding", "base64"}}; }
json array_of(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

json time() {
  return {{"title", "time"},
          {"type", "object"},
          {"properties", {{"sec", uint()}, {"nsec", {{"type", "integer"}, {"minimum", 0},
                                                      {"maximum", 999999999}}}}}};
}
json duration() {
  return {{"title", "duration"},
          {"type", "object"},
          {"properties", {{"sec", integer()}, {"nsec", uint()}}}};
}
json vector3() {
  return object("foxglove.Vector3", {{"x", number()}, {"y", number()}, {"z", number()}});
}
json point3() {
  return object("foxglove.Point3", {{"x", number()}, {"y", number()}, {"z", number()}});
}
json quaternion() {
  return object("foxglove.Quaternion",
                {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
json pose() {
  return object("foxglove.Pose", {{"position", vector3()}, {"orientation", quaternion()}});
}
json color() {
  return object("foxglove.Color", {{"r", number()}, {"g", number()}, {"b", number()},
                                   {"a", number()}});
}
json packed_element_field() {
  json types = json::array();
  const char* names[] = {"UNKNOWN", "UINT8", "INT8", "UINT16", "INT16",
                         "UINT32",  "INT32", "FLOAT32", "FLOAT64"};
  for (int i = 0; i < 9; ++i) types.push_back({{"title", names[i]}, {"const", i}});
  return object("foxglove.PackedElementField",
                {{"name", string()}, {"offset", uint()},
                 {"type", {{"title", "foxglove.NumericType"}, {"oneOf", types}}}});
}

Schema make(const std::string& name, json properties) {
  json s = {{"title", name}, {"type", "object"}, {"properties", std::move(properties)}};
  return {name, "jsonschema", s.dump()};
}

json line_primitive() {
  json kinds = json::array({{{"title", "LINE_STRIP"}, {"const", 0}},
                            {{"title", "LINE_LOOP"}, {"const", 1}},
                            {{"title", "LINE_LIST"}, {"const", 2}}});
  return object("foxglove.LinePrimitive",
                {{"type", {{"title", "foxglove.LineType"}, {"oneOf", kinds}}},
                 {"pose", pose()},
                 {"thickness", number()},
                 {"scale_invariant", boolean()},
                 {"points", array_of(point3())},
                 {"color", color()},
                 {"colors", array_of(color())},
                 {"indices", array_of(uint())}});
}

json sphere_primitive() {
  return object("foxglove.SpherePrimitive",
                {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
}

json text_primitive() {
  return object("foxglove.TextPrimitive",
                {{"pose", pose()}, {"billboard", boolean()}, {"font_size", number()},
                 {"scale_invariant", boolean()}, {"color", color()}, {"text", string()}});
}

json scene_entity() {
  json generic = {{"type", "object"}};
  return object(
      "foxglove.SceneEntity",
      {{"timestamp", time()},
       {"frame_id", string()},
       {"id", string()},
       {"lifetime", duration()},
       {"frame_locked", boolean()},
       {"metadata", array_of(object("foxglove.KeyValuePair",
                                    {{"key", string()}, {"value", string()}}))},
       {"arrows", array_of(generic)},
       {"cubes", array_of(generic)},
       {"spheres", array_of(sphere_primitive())},
       {"cylinders", array_of(generic)},
       {"lines", array_of(line_primitive())},
       {"triangles", array_of(generic)},
       {"texts", array_of(text_primitive())},
       {"models", array_of(generic)}});
}

json schema_of(const json& v) {
  if (v.is_boolean()) return boolean();
  if (v.is_number_integer()) return integer();
  if (v.is_number()) return number();
  if (v.is_string()) return string();
  if (v.is_array()) return array_of(v.empty() ? number() : schema_of(v.front()));
  if (v.is_object()) {
    json props = json::object();
    for (const auto& [k, x] : v.items()) props[k] = schema_of(x);
    return {{"type", "object"}, {"properties", props}};
  }
  return json::object();
}

}  // namespace

Schema point_cloud_schema() {
  return make("foxglove.PointCloud",
              {{"timestamp", time()}, {"frame_id", string()}, {"pose", pose()},
               {"point_stride", uint()}, {"fields", array_of(packed_element_field())},
               {"data", bytes()}});
}

Schema grid_schema() {
  return make("foxglove.Grid",
              {{"timestamp", time()}, {"frame_id", string()}, {"pose", pose()},
               {"column_count", uint()},
               {"cell_size", object("foxglove.Vector2", {{"x", number()}, {"y", number()}})},
               {"row_stride", uint()}, {"cell_stride", uint()},
               {"fields", array_of(packed_element_field())}, {"data", bytes()}});
}

Schema location_fix_schema() {
  json cov_types = json::array({{{"title", "UNKNOWN"}, {"const", 0}},
                                {{"title", "APPROXIMATED"}, {"const", 1}},
                                {{"title", "DIAGONAL_KNOWN"}, {"const", 2}},
                                {{"title", "KNOWN"}, {"const", 3}}});
  json cov = array_of(number());
  cov["minItems"] = 9;
  cov["maxItems"] = 9;
  return make("foxglove.LocationFix",
              {{"timestamp", time()}, {"frame_id", string()}, {"latitude", number()},
               {"longitude", number()}, {"altitude", number()}, {"position_covariance", cov},
               {"position_covariance_type",
                {{"title", "foxglove.PositionCovarianceType"}, {"oneOf", cov_types}}}});
}

Schema pose_in_frame_schema() {
  return make("foxglove.PoseInFrame",
              {{"timestamp", time()}, {"frame_id", string()}, {"pose", pose()}});
}

Schema frame_transform_schema() {
  return make("foxglove.FrameTransform",
              {{"timestamp", time()}, {"parent_frame_id", string()},
               {"child_frame_id", string()}, {"translation", vector3()},
               {"rotation", quaternion()}});
}

Schema scene_update_schema() {
  json deletion = object("foxglove.SceneEntityDeletion",
                         {{"timestamp", time()}, {"type", uint()}, {"id", string()}});
  return make("foxglove.SceneUpdate",
              {{"deletions", array_of(deletion)}, {"entities", array_of(scene_entity())}});
}

Schema schema_from_sample(const std::string& name, const json& sample) {
  json s = schema_of(sample);
  s["title"] = name;
  return {name, "jsonschema", s.dump()};
}

std::string base64(const uint8_t* data, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8) | data[i + 2];
    for (int k = 3; k >= 0; --k) out.push_back(kAlphabet[(v >> (6 * k)) & 63u]);
  }
  if (i < size) {
    uint32_t v = uint32_t{data[i]} << 16;
    if (i + 1 < size) v |= uint32_t{data[i + 1]} << 8;
    out.push_back(kAlphabet[(v >> 18) & 63u]);
    out.push_back(kAlphabet[(v >> 12) & 63u]);
    out.push_back(i + 1 < size ? kAlphabet[(v >> 6) & 63u] : '=');
    out.push_back('=');
  }
  return out;
}

}  // namespace orchard::foxglove
