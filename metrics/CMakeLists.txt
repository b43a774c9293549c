# Result records, confidence intervals, the paper's tables and their writers. Depends on
# nothing else in the repository (and never on the simulator).
tts_library(tts_metrics
  SRCS result_record.cc config_mix.cc wilson.cc table1.cc report_writer.cc markdown_writer.cc
       csv_writer.cc json_writer.cc relation_metrics.cc table2.cc two_proportions.cc stage_taxonomy.cc
  DEPS nlohmann_json::nlohmann_json)
