#include "qgc_plan_commands.hpp"

namespace aerie::guidance::detail {
namespace {

struct CommandInfo {
  int id;
  const char* name;
  const char* refusal;  // nullptr for the commands the import converts
};

constexpr const char* kCamera =
    "aerie's thermal camera captures at payload.thermal_camera.rate_hz through every mission, "
    "so it takes no trigger commands: remove it (in a survey, set the camera to none)";
constexpr const char* kHeading =
    "aerie holds one heading for a whole mission (yaw_deg) and cannot point at a region of "
    "interest: remove it";
constexpr const char* kMount =
    "aerie's cameras are fixed (the landing camera and the thermal camera look straight down): "
    "remove it";
constexpr const char* kHold = "make it a waypoint with a hold time (NAV_WAYPOINT param 1)";
constexpr const char* kVtol = "aerie flies a multirotor: use NAV_TAKEOFF or NAV_LAND";

// MAV_CMD values and names from MAVLink's common.xml.
constexpr CommandInfo kCommands[] = {
    {16, "NAV_WAYPOINT", nullptr},
    {17, "NAV_LOITER_UNLIM",
     "an unlimited loiter never ends, and aerie's missions do: make it a waypoint with a hold "
     "time"},
    {18, "NAV_LOITER_TURNS", "a multirotor hovers rather than circles: use NAV_LOITER_TIME"},
    {19, "NAV_LOITER_TIME", nullptr},
    {20, "NAV_RETURN_TO_LAUNCH", nullptr},
    {21, "NAV_LAND", nullptr},
    {22, "NAV_TAKEOFF", nullptr},
    {31, "NAV_LOITER_TO_ALT", "give the altitude to the next waypoint instead"},
    {82, "NAV_SPLINE_WAYPOINT",
     "aerie flies straight segments between waypoints: make it a plain waypoint (NAV_WAYPOINT)"},
    {84, "NAV_VTOL_TAKEOFF", kVtol},
    {85, "NAV_VTOL_LAND", kVtol},
    {93, "NAV_DELAY", kHold},
    {112, "CONDITION_DELAY", kHold},
    {114, "CONDITION_DISTANCE", "remove it: aerie flies every segment to its end"},
    {115, "CONDITION_YAW", kHeading},
    {177, "DO_JUMP",
     "aerie flies a mission once or cyclically: only a last item that jumps back to the first "
     "waypoint, repeated forever (-1), is converted (to repeat: cyclic)"},
    {178, "DO_CHANGE_SPEED", nullptr},
    {181, "DO_SET_RELAY", "aerie has no relays to set: remove it"},
    {183, "DO_SET_SERVO", "aerie has no servos to set: remove it"},
    {189, "DO_LAND_START", "aerie always lands on its station: remove it"},
    {195, "DO_SET_ROI_LOCATION", kHeading},
    {197, "DO_SET_ROI_NONE", kHeading},
    {201, "DO_SET_ROI", kHeading},
    {203, "DO_DIGICAM_CONTROL", kCamera},
    {205, "DO_MOUNT_CONTROL", kMount},
    {206, "DO_SET_CAM_TRIGG_DIST", kCamera},
    {214, "DO_SET_CAM_TRIGG_INTERVAL", kCamera},
    {530, "SET_CAMERA_MODE", kCamera},
    {1000, "DO_GIMBAL_MANAGER_PITCHYAW", kMount},
    {2000, "IMAGE_START_CAPTURE", kCamera},
    {2001, "IMAGE_STOP_CAPTURE", kCamera},
    {2500, "VIDEO_START_CAPTURE", kCamera},
    {2501, "VIDEO_STOP_CAPTURE", kCamera},
};

const CommandInfo* find(int command) {
  for (const CommandInfo& c : kCommands) {
    if (c.id == command) return &c;
  }
  return nullptr;
}

}  // namespace

const char* command_name(int command) {
  const CommandInfo* c = find(command);
  return c ? c->name : "";
}

std::string refusal(int command) {
  const CommandInfo* c = find(command);
  if (c && c->refusal) return c->refusal;
  return "it is not a command aerie converts (docs/mission-file.md lists those it does): "
         "remove it";
}

}  // namespace aerie::guidance::detail
