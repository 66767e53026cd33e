#pragma once

// Topic names, one per message type. QoS for each is in the XML profile, in the data_writer /
// data_reader profile of the same name (deploy/dds/hopsweep-local.xml).

namespace hopsweep::dds {

inline constexpr const char* kWorkRequestTopic = "hopsweep_work_requests";
inline constexpr const char* kAssignmentTopic = "hopsweep_assignments";
inline constexpr const char* kResultTopic = "hopsweep_results";
inline constexpr const char* kControlRequestTopic = "hopsweep_control_requests";
inline constexpr const char* kControlReplyTopic = "hopsweep_control_replies";
inline constexpr const char* kProgressTopic = "hopsweep_progress";

}  // namespace hopsweep::dds
