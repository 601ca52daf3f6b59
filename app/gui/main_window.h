#pragma once
#include <QMainWindow>

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Grabs the window as it is on screen and writes a PNG. False when the file cannot be written.
    bool saveScreenshot(const QString& file);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void restoreLayout();
    void saveLayout();
};
