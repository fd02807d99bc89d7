#include "audio/audio_device.h"

#include <fcntl.h>
#include <unistd.h>

#include <AL/al.h>
#include <AL/alc.h>

namespace tribbles::audio {
namespace {

// Points stderr at /dev/null for its lifetime (ALSA and OpenAL Soft write
// their probing diagnostics straight to file descriptor 2).
class QuietStderr {
public:
    QuietStderr() {
        saved_ = ::dup(2);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        if (saved_ >= 0) {
            ::dup2(saved_, 2);
            ::close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_ = -1;
};

} // namespace

bool AudioDevice::open(std::string* error) {
    close();
    QuietStderr quiet;
    device = alcOpenDevice(nullptr);
    if (!device) {
        *error = "no audio device";
        return false;
    }
    context = alcCreateContext(device, nullptr);
    if (!context || !alcMakeContextCurrent(context)) {
        *error = "the audio device refused a context";
        close();
        return false;
    }
    const ALCchar* spec = alcGetString(device, ALC_DEVICE_SPECIFIER);
    name = spec ? spec : "OpenAL device";
    has_latency = alIsExtensionPresent("AL_SOFT_source_latency") == AL_TRUE;
    return true;
}

void AudioDevice::close() {
    if (!device) return;
    QuietStderr quiet;
    alcMakeContextCurrent(nullptr);
    if (context) alcDestroyContext(context);
    alcCloseDevice(device);
    context = nullptr;
    device = nullptr;
}

} // namespace tribbles::audio
