# Triplets and the relation vocabulary: what controllers, scenarios and datasets share.
tts_library(tts_relations
  SRCS vocabulary.cc)
