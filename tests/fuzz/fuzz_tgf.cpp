// libFuzzer target: the .tgf skeleton reader (shape/SidecarFiles.cpp).
#include "FuzzSupport.h"
#include "shape/SidecarFiles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = zm::fuzz::bytesOf(data, size);
    zm::fuzz::expectParsedOrInputError([&] {
        const zm::Skeleton s = zm::parseTgf(text, "fuzz.tgf");
        if (s.joints.empty()) zm::fuzz::fail("skeleton without joints returned");
        for (const zm::Vec3& p : s.joints)
            if (!p.allFinite()) zm::fuzz::fail("non-finite joint returned");
        for (const zm::Bone& b : s.bones)
            if (b.parent < 0 || b.parent >= s.jointCount() || b.child < 0 || b.child >= s.jointCount() ||
                b.parent == b.child)
                zm::fuzz::fail("bone with a bad joint index returned");
    });
    return 0;
}
