#include "PngWriter.hpp"

#include <cpl_vsi.h>
#include <gdal.h>

#include <atomic>
#include <cstddef>

#include <vector>

#include "io/GdalSession.hpp"
#include "stp/Error.hpp"

namespace stp::io {

void writePng(const render::Image& image, const std::string& path) {
  GdalErrorCapture gdalErrors;
  const GDALDriverH memDriver = GDALGetDriverByName("MEM");
  const GDALDriverH pngDriver = GDALGetDriverByName("PNG");
  if (memDriver == nullptr || pngDriver == nullptr) throw IoError("GDAL lacks the MEM or PNG driver");
  DatasetHandle canvas(GDALCreate(memDriver, "", image.width(), image.height(), 3, GDT_Byte, nullptr));
  if (!canvas)
    throw IoError("cannot allocate a " + std::to_string(image.width()) + " x " +
                  std::to_string(image.height()) + " image: " + gdalErrors.lastMessage());
  std::vector<std::uint8_t> channel(image.pixels().size());
  for (int band = 1; band <= 3; ++band) {
    for (std::size_t i = 0; i < channel.size(); ++i) {
      const render::Rgb p = image.pixels()[i];
      channel[i] = band == 1 ? p.r : (band == 2 ? p.g : p.b);
    }
    if (GDALRasterIO(GDALGetRasterBand(canvas.get(), band), GF_Write, 0, 0, image.width(), image.height(),
                     channel.data(), image.width(), image.height(), GDT_Byte, 0, 0) != CE_None) {
      throw IoError("cannot fill the image: " + gdalErrors.lastMessage());
    }
  }
  DatasetHandle png(GDALCreateCopy(pngDriver, path.c_str(), canvas.get(), FALSE, nullptr, nullptr, nullptr));
  if (!png) throw IoError("'" + path + "': cannot write PNG: " + gdalErrors.lastMessage());
  png.close();
  if (gdalErrors.failed())
    throw IoError("'" + path + "': writing the PNG failed: " + gdalErrors.lastMessage());
  // GDAL's PNG driver leaves a .aux.xml beside the file only when asked; nothing to clean.
}

std::string encodePng(const render::Image& image) {
  // A name of its own per call, so that concurrent calls do not share a memory file.
  static std::atomic<unsigned long long> counter{0};
  const std::string path = "/vsimem/stp_png_" + std::to_string(counter.fetch_add(1)) + ".png";
  try {
    writePng(image, path);
  } catch (...) {
    VSIUnlink(path.c_str());
    throw;
  }
  vsi_l_offset size = 0;
  GByte* bytes = VSIGetMemFileBuffer(path.c_str(), &size, TRUE);
  if (bytes == nullptr) throw IoError("the encoded PNG went missing from GDAL's memory files");
  std::string png(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size));
  VSIFree(bytes);
  return png;
}

}  // namespace stp::io
