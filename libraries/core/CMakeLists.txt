# libswimCore: what every swimFoam library shares (bounded keyword reads)
swim_add_library(swimCore)
