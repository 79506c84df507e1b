// libFuzzer target: the .dmat dense matrix reader, ASCII and binary (shape/SidecarFiles.cpp).
#include "FuzzSupport.h"
#include "shape/SidecarFiles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes = zm::fuzz::bytesOf(data, size);
    zm::fuzz::expectParsedOrInputError([&] {
        const Eigen::MatrixXd m = zm::parseDmat(bytes, "fuzz.dmat");
        if (!m.allFinite()) zm::fuzz::fail("non-finite matrix returned");
        // The header cannot announce more values than the file holds.
        if (static_cast<double>(m.rows()) * static_cast<double>(m.cols()) > static_cast<double>(size))
            zm::fuzz::fail("matrix larger than its file returned");
    });
    return 0;
}
