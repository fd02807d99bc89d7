// The world's gravity, along -y: physics accelerates the tribbles by it and
// the fur sags along it (fur/fur_bend.h measures the sag in units of it).
#pragma once

namespace tribbles {

inline constexpr double kGravity = 9.81; // m/s^2

} // namespace tribbles
