// The 9th DIMACS shortest-path challenge formats (design.md, "Contracts"): `.gr` ("p sp N M",
// arcs "a U V W"), `.co` ("p aux sp co N", "v ID X Y"), ids from 1, "c" comment lines; and a place
// file ("node_id place_id" per line, ids as in the .gr). Every error names the file and the line;
// negative costs, unknown node ids and malformed lines are refused.
#pragma once

#include <string>

#include "exec/app/datasets/place_graph.h"
#include "exec/status.h"

namespace toponav::app::datasets {

exec::Status LoadDimacs(const std::string& gr, const std::string& co, const std::string& places,
                        PlaceGraph* out);
// STEM.gr, STEM.co and STEM.places.txt (costs and coordinates rounded to integers).
exec::Status WriteDimacs(const PlaceGraph& g, const std::string& stem);

}  // namespace toponav::app::datasets
