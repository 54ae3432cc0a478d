// svs_image_match A B: compares two images with the golden-image tolerance of
// image_compare.h (any channel over 0.05 fails a pixel; a match needs at most
// 0.5% failing pixels and a mean error under 0.01). Prints the figures; exit 0
// on a match, 1 otherwise, 2 when an image cannot be read. Used by
// scripts/kernel-tests.sh on the KMS screen grabbed from the qemu guest.
#include <cstdio>
#include <iostream>

#include "image_compare.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: svs_image_match IMAGE REFERENCE\n");
    return 2;
  }
  auto a = svs::display::read_image_rgba(argv[1]);
  auto b = svs::display::read_image_rgba(argv[2]);
  for (const auto* r : {&a, &b}) {
    if (!*r) {
      std::fprintf(stderr, "svs_image_match: %s\n", r->error().message.c_str());
      return 2;
    }
  }
  if (a->width != b->width || a->height != b->height) {
    std::fprintf(stderr, "svs_image_match: sizes differ: %dx%d and %dx%d\n", a->width, a->height, b->width, b->height);
    return 1;
  }
  const svs::test::ImageMatch m = svs::test::compare_images(*a, *b);
  std::cout << "svs_image_match: " << m << (m.matches ? " (match)" : " (NO match)") << "\n";
  return m.matches ? 0 : 1;
}
