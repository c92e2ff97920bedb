#pragma once
// The fourth prescribed output besides the three position coordinates (paper Sec. II): zero
// (or a given) sideslip, or a given heading. Used by trim, the inverse methods and the
// transmission-zero analysis alike.
namespace tss::core {

enum class ExtraCondition { kSideslip, kHeading };

}  // namespace tss::core
