// libFuzzer target: configuration.json (energy/ConfigurationJson.cpp). A parsed
// configuration must serialise again and parse back.
#include "FuzzSupport.h"
#include "energy/Configuration.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = zm::fuzz::bytesOf(data, size);
    zm::Configuration c;
    if (!zm::fuzz::expectParsedOrInputError([&] { c = zm::parseConfigurationJson(text, "fuzz.json"); })) return 0;
    std::string again;
    try {
        again = zm::configurationToJson(c);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: cannot serialise a parsed configuration: %s\n", e.what());
        std::abort();
    }
    if (!zm::fuzz::expectParsedOrInputError([&] { zm::parseConfigurationJson(again, "again.json"); }))
        zm::fuzz::fail("serialised configuration does not parse back");
    return 0;
}
