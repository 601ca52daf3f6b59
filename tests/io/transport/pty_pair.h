#pragma once
// A pseudo-terminal pair for tests: the test plays the device on the master side, the code under test opens
// the slave path (or a symlink to it) like a serial port. The slave fd is held open, as the simulated bench
// does, so a host can come and go; closing both ends is a hang-up.
#include <QByteArray>
#include <QElapsedTimer>
#include <QFile>
#include <QString>
#include <QTest>
#include <cerrno>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace northseek::testing {

class PtyPair {
public:
    PtyPair() = default;
    ~PtyPair() { close(); }
    PtyPair(const PtyPair&) = delete;
    PtyPair& operator=(const PtyPair&) = delete;

    bool open() {
        char name[256] = {};
        if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0)
            return false;
        termios tio{};
        if (::tcgetattr(slave_, &tio) == 0) {
            ::cfmakeraw(&tio);
            ::tcsetattr(slave_, TCSANOW, &tio);
        }
        ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
        path_ = QString::fromLocal8Bit(name);
        return true;
    }
    void close() {
        if (master_ >= 0)
            ::close(master_);
        if (slave_ >= 0)
            ::close(slave_);
        master_ = slave_ = -1;
    }
    bool isOpen() const { return master_ >= 0; }
    const QString& path() const { return path_; }

    void write(const QByteArray& bytes) {
        qsizetype done = 0;
        QElapsedTimer t;
        t.start();
        while (done < bytes.size() && t.elapsed() < 2000) {
            const ssize_t n = ::write(master_, bytes.constData() + done, size_t(bytes.size() - done));
            if (n > 0)
                done += n;
            else
                QTest::qWait(1);
        }
    }
    QByteArray readAvailable() {
        QByteArray out;
        char buf[4096];
        for (;;) {
            const ssize_t n = ::read(master_, buf, sizeof buf);
            if (n <= 0)
                break;
            out.append(buf, int(n));
        }
        return out;
    }
    // Reads until `pattern` has arrived (pumping the Qt event loop meanwhile) or timeout.
    QByteArray readUntil(const QByteArray& pattern, int timeoutMs = 2000) {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeoutMs) {
            pending_ += readAvailable();
            const auto i = pending_.indexOf(pattern);
            if (i >= 0) {
                QByteArray out = pending_.left(i + pattern.size());
                pending_.remove(0, i + pattern.size());
                return out;
            }
            QTest::qWait(2);
        }
        return {};
    }

private:
    int master_ = -1;
    int slave_ = -1;
    QString path_;
    QByteArray pending_;
};

// Points `link` at `target` atomically (rename over), as the simulated bench's linkDir does.
inline bool pointLink(const QString& link, const QString& target) {
    const QString tmp = link + QStringLiteral(".tmp");
    QFile::remove(tmp);
    if (!QFile::link(target, tmp))
        return false;
    return ::rename(QFile::encodeName(tmp).constData(), QFile::encodeName(link).constData()) == 0;
}

} // namespace northseek::testing
