#include "graintwin/vision/illumination.h"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"

namespace graintwin::vision {
namespace {

// Monomials u^i v^j with i + j <= degree (u, v normalised to [-1, 1]), in a fixed order.
void monomials(double u, double v, int degree, std::vector<double>& out) {
  out.clear();
  double ui = 1;
  for (int i = 0; i <= degree; ++i, ui *= u) {
    double vj = 1;
    for (int j = 0; i + j <= degree; ++j, vj *= v) out.push_back(ui * vj);
  }
}

}  // namespace

cv::Mat fitIllumination(const cv::Mat& grey, const cv::Mat& weight_mask, int degree) {
  GT_ASSERT(grey.type() == CV_32F && weight_mask.type() == CV_8U &&
            grey.size() == weight_mask.size());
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
  // Evaluate row by row: a_i(v) = sum_j c_ij v^j, then Horner in u.
  std::vector<double> a(degree + 1);
  for (int y = 0; y < grey.rows; ++y) {
    const double v = y * sv - 1;
    int k = 0;
    for (int i = 0; i <= degree; ++i) {
      double vj = 1;
      a[i] = 0;
      for (int j = 0; i + j <= degree; ++j, vj *= v) a[i] += coef.at<double>(k++) * vj;
    }
    float* row = field.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const double u = x * su - 1;
      double f = a[degree];
      for (int i = degree - 1; i >= 0; --i) f = f * u + a[i];
      row[x] = static_cast<float>(f);
    }
  }
  return field;
}

}  // namespace graintwin::vision
