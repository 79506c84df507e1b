// libFuzzer target: NAME.shape.json annotations (shape/AnnotationsJson.cpp), without
// loading referenced .tgf/.dmat files (those readers have their own targets). A parsed
// file must serialise again and parse back.
#include "FuzzSupport.h"
#include "shape/AnnotationsJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = zm::fuzz::bytesOf(data, size);
    zm::ShapeAnnotations a;
    if (!zm::fuzz::expectParsedOrInputError(
            [&] { a = zm::parseAnnotationsJson(text, "fuzz.shape.json", "/nonexistent", /*loadFiles=*/false); }))
        return 0;
    std::string again;
    try {
        again = zm::annotationsToJson(a);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: cannot serialise parsed annotations: %s\n", e.what());
        std::abort();
    }
    if (!zm::fuzz::expectParsedOrInputError(
            [&] { zm::parseAnnotationsJson(again, "again.shape.json", "/nonexistent", false); }))
        zm::fuzz::fail("serialised annotations do not parse back");
    return 0;
}
