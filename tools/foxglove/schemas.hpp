#pragma once
/// JSON Schema definitions of the Foxglove well-known message schemas this project writes
/// (foxglove.PointCloud, Grid, LocationFix, PoseInFrame, FrameTransform, SceneUpdate; field
/// names and types as in Foxglove's published schemas), and a schema derived from a sample
/// JSON message for the project's own status/tracking messages. Messages are JSON with byte
/// fields as base64 strings, which Foxglove decodes for its well-known schemas.

#include <nlohmann/json.hpp>
#include <string>

namespace orchard::foxglove {

/// A schema as MCAP and the Foxglove WebSocket protocol carry it.
struct Schema {
  std::string name;                    ///< e.g. "foxglove.Grid"
  std::string encoding = "jsonschema";
  std::string data;                    ///< the JSON Schema text
};

Schema point_cloud_schema();
Schema grid_schema();
Schema location_fix_schema();
Schema pose_in_frame_schema();
Schema frame_transform_schema();
Schema scene_update_schema();

/// A JSON Schema that types every field of `sample` (integer, number, boolean, string,
/// nested objects and arrays of numbers), named `name`.
Schema schema_from_sample(const std::string& name, const nlohmann::json& sample);

/// RFC 4648 base64 (with padding), as JSON carries bytes fields.
std::string base64(const uint8_t* data, std::size_t size);

}  // namespace orchard::foxglove
