#pragma once
// `tss_inverse MANEUVER.yaml [-o OUT.csv] [--method ...] [--report R.json] [--quiet]`: the
// contract of docs/maneuver-format.md.
namespace tss::app {
int run_command(int argc, char** argv);
}
