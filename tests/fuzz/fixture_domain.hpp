// The small domain the command-line and lesson fuzz targets run on (written into their private
// folders as d.json): a square with a circular hole, a distance density and a two-layer ring, so
// every stage has steps and a run stays well under a second.
#pragma once

namespace hymesh::fuzz {

inline const char* const kFixtureDomain = R"({
  "name": "fuzz square with a ringed hole",
  "loops": [
    { "name": "outer", "kind": "outer", "curves": [
        { "type": "segment", "from": [-2, -2], "to": [2, -2] },
        { "type": "segment", "from": [2, -2], "to": [2, 2] },
        { "type": "segment", "from": [2, 2], "to": [-2, 2] },
        { "type": "segment", "from": [-2, 2], "to": [-2, -2] } ] },
    { "name": "hole", "kind": "hole", "curves": [
        { "type": "circle", "center": [0, 0], "radius": 0.5, "ccw": false } ] }
  ],
  "density": { "type": "distance", "h0": 0.1, "growth": 0.3, "hmax": 0.6, "loops": ["hole"] },
  "zones": [ { "type": "ring", "inner": "hole", "offset": 0.2, "layers": 2 } ]
})";

}  // namespace hymesh::fuzz
