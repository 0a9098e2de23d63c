// libFuzzer harness: a samples.csv as `whatif --samples` and the replay window import it.
// Expected: the samples, or InvalidRecord / RecordsError naming the place.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SessionExport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QString path = softcpm::fuzz::writeScratchFile(data, size, "samples.csv");
    try {
        const auto samples = softcpm::importSamplesCsv(path);
        (void)samples;
    } catch (const softcpm::RecordsError&) {
    }
    return 0;
}
