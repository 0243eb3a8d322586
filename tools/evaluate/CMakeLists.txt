umbra_add_program(evaluate
  SOURCES main.cpp evaluation.cpp report_text.cpp report_json.cpp report_plot.cpp
  DEPS umbra_eval umbra_viz umbra_io umbra_geo umbra_app)
