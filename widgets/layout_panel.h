#pragma once
// The layout view's dock (issue #7): the layout diagram with a line saying which range it
// shows (and a button to show all), under it the metrics view (table, width plot, progress).

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSplitter;

namespace ps::gui {

class LayoutController;
class LayoutDiagram;
class MetricsPanel;

class LayoutPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LayoutPanel(LayoutController* controller, QWidget* parent = nullptr);

  LayoutController* controller() const { return controller_; }
  LayoutDiagram* diagram() const { return diagram_; }
  MetricsPanel* metrics() const { return metrics_; }
  QLabel* rangeLabel() const { return range_; }
  QLabel* messageLabel() const { return message_; }
  QComboBox* orderBox() const { return order_; }

 private:
  void showRange();

  LayoutController* controller_;
  LayoutDiagram* diagram_;
  MetricsPanel* metrics_;
  QLabel* range_;
  QLabel* message_;
  QPushButton* reset_;
  QComboBox* order_;
};

}  // namespace ps::gui
