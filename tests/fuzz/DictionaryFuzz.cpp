// libFuzzer target for the dictionary reader: any text, read through every typed lookup, range
// check, sub-dictionary, list and the unknown-key check, must either work or raise an InputError
// (a message for the user); any other exception, a crash or a sanitizer report is a bug.

#include "core/Defaults.h"
#include "core/Dictionary.h"

#include <cstddef>
#include <cstdint>
#include <string>

using namespace tfsph;

namespace {

// Keys of the real dictionaries, so that the lookups meet the fuzzed content.
const char* const kKeys[] = {"endTime", "libs",  "kernel", "type",       "hdx",      "cfl",
                             "blocks",  "walls", "domain", "min",        "max",      "gravity",
                             "water",   "rho0",  "eos",    "name",       "periodic", "dimension",
                             "shape",   "open",  "keep",   "checkpoint", "diagnosis"};

template <class F> void tolerate(F f) {
    try {
        f();
    } catch (const InputError&) {
    }
}

void exercise(const Dictionary& d, int depth) {
    for (const char* k : kKeys) {
        tolerate([&] { d.get<double>(k, allowed::range(0.0, 1.0, true, false)); });
        tolerate([&] { d.get<int>(k, allowed::atLeast(0)); });
        tolerate([&] { d.get<bool>(k); });
        tolerate([&] { d.get<std::string>(k, allowed::oneOf({"a", "b"})); });
        tolerate([&] { d.get<std::vector<std::string>>(k); });
        tolerate([&] { d.get<std::vector<double>>(k); });
        tolerate([&] { d.getVec<2>(k); });
        tolerate([&] { d.getVec<3>(k); });
        tolerate([&] { d.getOr<double>(k, 1.0); });
        tolerate([&] { d.where(k); });
        if (depth < 3 && d.has(k)) { // only into what the input holds: bounded work per byte
            tolerate([&] { exercise(d.sub(k), depth + 1); });
            tolerate([&] {
                for (const auto& e : d.list(k)) exercise(e, depth + 1);
            });
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tolerate([&] {
        // With the defaults of a real file, so that lookups also fall back to them.
        auto d = Dictionary::fromString(text, "fuzz", Defaults::dictionary("controlDict"));
        exercise(d, 0);
        d.checkAllKeysUsed();
    });
    return 0;
}
