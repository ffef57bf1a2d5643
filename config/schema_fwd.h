// MapSchema and Tag declared without the schema machinery, for configuration headers that
// only name their structs' schemas (`SchemaOf`): plain configuration stays light.
#pragma once

namespace testbed::config {

template <class T>
struct Tag;

template <class S>
class MapSchema;

}  // namespace testbed::config
