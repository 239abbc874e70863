// libFuzzer target for the regions JSON: parsing, then the checks against a mesh. Any
// exception other than InputError, any crash or hang is a bug.
#include "decimate/regions.hpp"
#include "io/input_error.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        auto regions = decimo::parse_regions(text, "fuzz.json");
        decimo::validate_regions(regions, 1000, false, "fuzz.json");
        decimo::validate_regions(regions, 1000, true, "fuzz.json");
        // What the viewer writes must read back.
        decimo::parse_regions(decimo::regions_to_json(regions), "again.json");
        for (const auto& g : regions)
            (void)g.contains(7, {0.5, 0.5, 0.5});
    } catch (const decimo::InputError&) {
    }
    return 0;
}
