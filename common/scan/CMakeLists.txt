umbra_add_stage(scan SOURCES projection.cpp clustering.cpp normals.cpp foliage.cpp preprocess.cpp DEPS umbra_core)
