#include "neuroloop/app/cli.hpp"

int main(int argc, char** argv) { return neuroloop::app::main(argc, argv); }
