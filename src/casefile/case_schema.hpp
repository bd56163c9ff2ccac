#pragma once
// The whole case-file schema: the sections of the run as a whole ([run], [output],
// [checkpoint]) plus those each part declares (sph: [domain], [fluid...], [probes]; fem:
// [structure...]). A library of its own, above sph and fem, so that the executable, the tests
// and the fuzz targets read cases with one schema without compiling app sources.
#include "config/schema.hpp"

namespace seiche::casefile {

const config::Schema& case_schema();

}  // namespace seiche::casefile
