// The OpenAL output: device and context, opened quietly. With no sound card
// ALSA prints pages of diagnostics on stderr while OpenAL Soft probes it;
// they are swallowed (stderr points at /dev/null while the device opens),
// and the caller prints one line instead.
#pragma once
#include <string>

struct ALCdevice_struct;  // OpenAL's opaque handles (AL/alc.h), not included here
struct ALCcontext_struct;

namespace tribbles::audio {

struct AudioDevice {
    ALCdevice_struct* device = nullptr;
    ALCcontext_struct* context = nullptr;
    std::string name;             // what OpenAL calls it ("Wave File Writer", "ALSA Default", ...)
    bool has_latency = false;     // AL_SOFT_source_latency: playback offset with the device's latency

    AudioDevice() = default;
    ~AudioDevice() { close(); }
    AudioDevice(const AudioDevice&) = delete;
    AudioDevice& operator=(const AudioDevice&) = delete;

    // The default device; false with one line in *error.
    bool open(std::string* error);
    void close();
    bool is_open() const { return context != nullptr; }
};

} // namespace tribbles::audio
