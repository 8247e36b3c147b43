#pragma once

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <string>

// A huge Byte GeoTIFF in UTM 49N (the orchard's zone, 0.1 m pixels from 294000 E, 1354000 N) whose tiles are never
// written (SPARSE_OK): kilobytes on disk, width x height x bands bytes decoded. For the bounds on decoding and copying.
inline bool writeSparseUtmTiff(const std::string& path, int width, int height, int bands) {
    GDALAllRegister();
    char** co = CSLSetNameValue(CSLSetNameValue(nullptr, "TILED", "YES"), "SPARSE_OK", "TRUE");
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.c_str(), width, height, bands, GDT_Byte, co);
    CSLDestroy(co);
    if (!ds) return false;
    double gt[6] = {294000.0, 0.1, 0, 1354000.0, 0, -0.1};
    ds->SetGeoTransform(gt);
    OGRSpatialReference utm;
    utm.importFromEPSG(32649);
    ds->SetSpatialRef(&utm);
    GDALClose(ds);
    return true;
}
