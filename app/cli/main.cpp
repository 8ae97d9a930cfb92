// seastate: the command line of SeaState (app/cli/Cli.h holds its parsing and dispatch).
#include "Cli.h"

#include <iostream>

int main(int argc, char** argv) {
    return seastate::app::runCli(argc, argv, std::cout, std::cerr);
}
