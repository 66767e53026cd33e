#include <iostream>

#include "client/cli.h"

int main(int argc, char** argv) { return hopsweep::client::RunCli(argc, argv, std::cout, std::cerr); }
