// SPDX-License-Identifier: GPL-3.0-or-later
#include "map/VectorColorMap.h"

namespace oceanrl::ui {

void VectorColorMap::draw(QCPPainter* painter) {
  if (!painter->modes().testFlag(QCPPainter::pmVectorized)) {
    QCPColorMap::draw(painter);
    if (!mMapData->isEmpty() && mMapImage.isNull())
      parentPlot()->setProperty(kDrawingIncomplete, true);
    return;
  }
  if (mMapData->isEmpty() || !mKeyAxis || !mValueAxis) return;
  if (mMapImageInvalidated) updateMapImage();
  if (mMapImage.isNull()) {
    parentPlot()->setProperty(kDrawingIncomplete, true);
    return;
  }
  // The cells are centred on the nodes: the image spans the nodes' range and half a cell
  // beyond each outer node (QCPColorMap with a loose boundary).
  const QCPRange keys = mMapData->keyRange(), values = mMapData->valueRange();
  QRectF imageRect(coordsToPixels(keys.lower, values.lower),
                   coordsToPixels(keys.upper, values.upper));
  imageRect = imageRect.normalized();
  const bool keyHorizontal = keyAxis()->orientation() == Qt::Horizontal;
  const int keySize = mMapData->keySize(), valueSize = mMapData->valueSize();
  const double halfWidth =
      0.5 * imageRect.width() / std::max(1, (keyHorizontal ? keySize : valueSize) - 1);
  const double halfHeight =
      0.5 * imageRect.height() / std::max(1, (keyHorizontal ? valueSize : keySize) - 1);
  if ((keyHorizontal ? keySize : valueSize) > 1 && (keyHorizontal ? valueSize : keySize) > 1)
    imageRect.adjust(-halfWidth, -halfHeight, halfWidth, halfHeight);
  const bool mirrorX = (keyHorizontal ? keyAxis() : valueAxis())->rangeReversed();
  const bool mirrorY = (keyHorizontal ? valueAxis() : keyAxis())->rangeReversed();
  const bool smooth = painter->renderHints().testFlag(QPainter::SmoothPixmapTransform);
  painter->setRenderHint(QPainter::SmoothPixmapTransform, mInterpolate);
  if (mirrorX || mirrorY)
    painter->drawImage(imageRect, mMapImage.mirrored(mirrorX, mirrorY));
  else
    painter->drawImage(imageRect, mMapImage);
  painter->setRenderHint(QPainter::SmoothPixmapTransform, smooth);
}

}  // namespace oceanrl::ui
