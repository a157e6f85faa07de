#pragma once

namespace acoga {
inline constexpr const char* version = "0.2.0";
}
