// libFuzzer target: the .seg reader (shape/SidecarFiles.cpp).
#include "FuzzSupport.h"
#include "shape/SidecarFiles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = zm::fuzz::bytesOf(data, size);
    zm::fuzz::expectParsedOrInputError([&] {
        const std::vector<int> ids = zm::parseSegmentation(text, "fuzz.seg");
        if (ids.empty()) zm::fuzz::fail("empty segmentation returned");
        for (int id : ids)
            if (id < 0) zm::fuzz::fail("negative segment id returned");
    });
    return 0;
}
