#include "widgets/layout_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include "widgets/layout_controller.h"
#include "widgets/layout_diagram.h"
#include "widgets/metrics_panel.h"

namespace ps::gui {

LayoutPanel::LayoutPanel(LayoutController* controller, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      diagram_(new LayoutDiagram(controller, this)),
      metrics_(new MetricsPanel(controller->metricsJob(), this)),
      range_(new QLabel(this)),
      message_(new QLabel(this)),
      reset_(new QPushButton(tr("Show All"), this)),
      order_(new QComboBox(this)) {
  order_->addItem(tr("as stored"), int(LayoutOrder::stored));
  order_->addItem(tr("first use (compact)"), int(LayoutOrder::compact));
  order_->setToolTip(tr("The rows' vertex order: the mesh's own, or its compact pre-order stream's (vertices renumbered "
                        "by first use: the stream the metrics measure)"));
  reset_->setToolTip(tr("Show every face and vertex (double click or 0 in the diagram)"));
  // The range line grows with the hover and selection: it must never widen the dock (a wider
  // diagram is a new render).
  range_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  range_->setMinimumWidth(0);
  message_->setWordWrap(true);
  message_->hide();
  auto* top = new QHBoxLayout;
  top->setContentsMargins(0, 0, 0, 0);
  top->addWidget(range_, 1);
  top->addWidget(order_);
  top->addWidget(reset_);
  auto* diagram_box = new QWidget(this);
  auto* diagram_layout = new QVBoxLayout(diagram_box);
  diagram_layout->setContentsMargins(0, 0, 0, 0);
  diagram_layout->addLayout(top);
  diagram_layout->addWidget(message_);
  diagram_layout->addWidget(diagram_, 1);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(diagram_box);
  splitter->addWidget(metrics_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  splitter->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(splitter);

  connect(reset_, &QPushButton::clicked, controller_, &LayoutController::resetRange);
  connect(order_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { controller_->setOrder(LayoutOrder(order_->itemData(index).toInt())); });
  connect(controller_, &LayoutController::orderChanged, this,
          [this](LayoutOrder order) { order_->setCurrentIndex(order_->findData(int(order))); });
  connect(controller_, &LayoutController::rangeChanged, this, &LayoutPanel::showRange);
  connect(controller_, &LayoutController::selectedChanged, this, &LayoutPanel::showRange);
  connect(controller_, &LayoutController::hoveredChanged, this, &LayoutPanel::showRange);
  connect(controller_, &LayoutController::meshChanged, this, [this] {
    message_->hide();
    showRange();
  });
  connect(controller_, &LayoutController::imageChanged, message_, &QWidget::hide);
  connect(controller_, &LayoutController::renderFailed, this, [this](const QString& message) {
    message_->setText(tr("<span style='color:#b00'>Layout failed: %1</span>").arg(message.toHtmlEscaped()));
    message_->show();
  });
  connect(metrics_, &MetricsPanel::measureRequested, controller_, &LayoutController::remeasure);
  showRange();
}

void LayoutPanel::showRange() {
  const LayoutRange& r = controller_->range();
  if (controller_->mesh() == nullptr) {
    range_->setText(tr("No mesh"));
    reset_->setEnabled(false);
    return;
  }
  QString text = tr("faces %1-%2, vertices %3-%4")
                     .arg(r.face_begin)
                     .arg(r.face_end == 0 ? 0 : r.face_end - 1)
                     .arg(r.vertex_begin)
                     .arg(r.vertex_end == 0 ? 0 : r.vertex_end - 1);
  const auto faces = [](FaceSpan span) {
    return span.second == span.first + 1 ? QString::number(span.first)
                                          : QStringLiteral("%1-%2").arg(span.first).arg(span.second - 1);
  };
  if (controller_->selected().second > controller_->selected().first)
    text += tr("; selected face %1").arg(faces(controller_->selected()));
  if (controller_->hovered().second > controller_->hovered().first)
    text += tr("; under the cursor %1").arg(faces(controller_->hovered()));
  range_->setText(text);
  reset_->setEnabled(!(r == controller_->fullRange()));
}

}  // namespace ps::gui
