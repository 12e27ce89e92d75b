#pragma once
// The built-in methods, one folder each, for the registry (registry.cpp).
#include <string>

#include "rsec/sparsify/method.h"

namespace rsec::sparsify {

Method rsecMethod();
Method spannerMethod();
Method hybridMethod();
Method relaxedMethod();
Method greedySpannerMethod();
Method spars2Method();

// The note of a spanner's k beyond ceil(|V|/2), where it is clamped (spanner/, hybrid/).
std::string spannerKNote(unsigned k, const RoadmapGraph& input);

}  // namespace rsec::sparsify
