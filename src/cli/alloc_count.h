// The heap allocations (operator new) made so far on the calling thread (cli/alloc_count.cc).
#pragma once

namespace fb {
long ThreadAllocations();
}  // namespace fb
