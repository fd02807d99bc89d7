// The camera modes of the demo, in the order M cycles through them.
#pragma once

namespace tribbles {

enum class CameraMode { Free, Flight, Follow };
constexpr int kCameraModeCount = 3;

const char* camera_mode_name(CameraMode m); // "free", "flight", "follow"
inline CameraMode next_camera_mode(CameraMode m) { return CameraMode((int(m) + 1) % kCameraModeCount); }

} // namespace tribbles
