#pragma once
// `tss_inverse trim`: trim a model in level flight, print the trim and its modes, and fly
// it open loop to show it stays put.
namespace tss::app {
int trim_command(int argc, char** argv);
}
