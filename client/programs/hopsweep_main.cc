#include <iostream>

#include "client/cli/cli.h"
#include "idl/participant.h"

int main(int argc, char** argv) {
  return hopsweep::dds::FinishProcess(hopsweep::client::RunCli(argc, argv, std::cout, std::cerr));
}
