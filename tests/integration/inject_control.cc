#include "tests/integration/inject_control.h"

#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/protocol/states.h"
#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"
#include "tests/integration/inject_roles.h"

namespace hopsweep::inject {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string Contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int InjectControl(dds::Participant& p, const std::string& command, const std::string& client_id,
                  const std::string& request_id, const std::string& argument) {
  const std::optional<protocol::ControlCommand> parsed = protocol::ParseControlCommand(command);
  if (!parsed) {
    std::printf("error: unknown control command %s\n", command.c_str());
    return 2;
  }
  auto* controls = p.CreateWriter(p.TopicFor(dds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
  auto* replies = p.CreateReader(p.TopicFor(dds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
  if (!WaitMatched(controls)) {
    std::printf("control: no coordinator matched\n");
    return 1;
  }
  protocol::ControlRequest request{client_id, request_id, *parsed, "", ""};
  if (*parsed == protocol::ControlCommand::kSubmit) {
    request.sweep_id = argument;  // the source its errors name, as `hopsweep submit` sends it
    request.argument = Contents(argument);
  } else {
    request.sweep_id = argument;
  }
  msg::ControlRequest m;
  wire::Encode(request, m);
  // Sent again every second until answered, as the CLI does; the first reply with these ids is
  // the one a client holding them would have taken.
  for (int i = 0; i < 2 * MatchTries(); ++i) {
    if (i % 20 == 0) controls->write(&m);
    msg::ControlReply reply;
    fdds::SampleInfo info;
    while (replies->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || reply.client_id() != client_id || reply.request_id() != request_id) continue;
      std::printf("reply ok=%d error=%s body=%s\n", reply.ok() ? 1 : 0, reply.error().c_str(), reply.body().c_str());
      return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("control: no reply\n");
  return 1;
}

}  // namespace hopsweep::inject
