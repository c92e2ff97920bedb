#pragma once
// `tss_inverse hq MODEL [--speed V | --speed-kt KT] [--response-type FILE]
// [--equivalent-delay S] [--json]`: ADS-33's small-amplitude criteria at a trimmed flight
// condition (docs/hq.md).
namespace tss::app {
int hq_command(int argc, char** argv);
}
