#include "perception/vision.h"

namespace uchile::perception {

Vision::Vision(const Params& params, ColourTable table, const ObjectDetector::Params& objects,
               const CameraSpec& camera, const RobotKinematics& kinematics,
               const LineDetector::Params& lines)
    : params_(params),
      table_(std::move(table)),
      objects_(objects),
      lines_(lines),
      camera_(camera, kinematics) {}

void Vision::Update(const Inputs& in, Output* out) {
  CameraPoseInputs pose = in.pose;
  if (!(pose.body_height > 0)) pose.body_height = params_.default_body_height;
  camera_.SetPose(pose);
  regions_.Update(*in.image, table_, &out->regions);
  objects_.Update(out->regions, camera_, &out->objects);
  lines_.Update(*in.image, out->regions.segmented.data(), camera_, &out->lines);
}

void ReadParams(ParamReader& reader, Vision::Params* params) {
  reader.Read("colour_table", &params->colour_table);
  reader.Read("default_body_height", &params->default_body_height);
  if (!(params->default_body_height > 0 && params->default_body_height < 1)) {
    throw ConfigError(reader.Where("default_body_height") + ": expected 0..1 m");
  }
}

}  // namespace uchile::perception
