umbra_add_stage(app SOURCES options.cpp run_main.cpp progress.cpp subcommands.cpp text_format.cpp DEPS umbra_io umbra_config)
