#include "graintwin/vision/illumination.h"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"

namespace graintwin::vision {
namespace {

// Monomials u^i v^j with i + j <= degree, in normalised coordinates [-1, 1].
void monomials(double u, double v, int degree, std::vector<double>& out) {
  out.clear();
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; i + j <= degree; ++j) out.push_back(std::pow(u, i) * std::pow(v, j));
}

}  // namespace

cv::Mat fitIllumination(const cv::Mat& grey, const cv::Mat& weight_mask, int degree) {
  GT_ASSERT(grey.type() == CV_32F && weight_mask.type() == CV_8U && grey.size() == weight_mask.size());
  const int step = std::max(1, std::min(grey.cols, grey.rows) / 120);
  const double su = 2.0 / std::max(1, grey.cols - 1), sv = 2.0 / std::max(1, grey.rows - 1);
  std::vector<double> basis;
  monomials(0, 0, degree, basis);
  const int n = static_cast<int>(basis.size());
  cv::Mat ata = cv::Mat::zeros(n, n, CV_64F), atb = cv::Mat::zeros(n, 1, CV_64F);
  int samples = 0;
  for (int y = 0; y < grey.rows; y += step)
    for (int x = 0; x < grey.cols; x += step) {
      if (!weight_mask.at<uchar>(y, x)) continue;
      monomials(x * su - 1, y * sv - 1, degree, basis);
      const double g = grey.at<float>(y, x);
      for (int a = 0; a < n; ++a) {
        atb.at<double>(a) += basis[a] * g;
        for (int b = 0; b < n; ++b) ata.at<double>(a, b) += basis[a] * basis[b];
      }
      ++samples;
    }
  cv::Mat field(grey.size(), CV_32F);
  cv::Mat coef;
  if (samples < 4 * n || !cv::solve(ata, atb, coef, cv::DECOMP_CHOLESKY)) {
    field.setTo(cv::mean(grey, weight_mask)[0]);
    return field;
  }
  for (int y = 0; y < grey.rows; ++y) {
    float* row = field.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) {
      monomials(x * su - 1, y * sv - 1, degree, basis);
      double f = 0;
      for (int a = 0; a < n; ++a) f += coef.at<double>(a) * basis[a];
      row[x] = static_cast<float>(f);
    }
  }
  return field;
}

}  // namespace graintwin::vision
