#pragma once
namespace kinegen {
inline constexpr const char* kKinegenVersion = "0.1.0";
}
