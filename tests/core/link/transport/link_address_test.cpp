// Link addresses as users write them: every accepted form, the round trip through ToString,
// and every refusal with a message that names what is wrong.

#include <QTest>

#include <string>

#include "link/transport/link_address.h"

namespace bps::link {
namespace {

LinkAddress MustParse(const std::string& text) {
  std::string error;
  const auto address = ParseLinkAddress(text, &error);
  if (!address) qFatal("'%s' refused: %s", text.c_str(), error.c_str());
  return *address;
}

// The message for a refused address; fails the test if the address is accepted.
std::string Refusal(const std::string& text) {
  std::string error;
  const auto address = ParseLinkAddress(text, &error);
  if (address) qFatal("'%s' accepted, expected a refusal", text.c_str());
  return error;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class LinkAddressTest : public QObject {
  Q_OBJECT

 private slots:
  void udpHostPort() {
    const LinkAddress a = MustParse("udp://127.0.0.1:5800");
    QCOMPARE(a.kind, LinkAddress::Kind::kUdp);
    QCOMPARE(a.host, std::string("127.0.0.1"));
    QCOMPARE(a.port, 5800);
    QVERIFY(a.bind_host.empty());
    QCOMPARE(a.bind_port, 0);
    QCOMPARE(a.ToString(), std::string("udp://127.0.0.1:5800"));
  }
  void udpHostName() {
    const LinkAddress a = MustParse("udp://robot-3.lab.example:1");
    QCOMPARE(a.host, std::string("robot-3.lab.example"));
    QCOMPARE(a.port, 1);
    const LinkAddress b = MustParse("udp://localhost:65535");
    QCOMPARE(b.port, 65535);
  }
  void udpIpv6() {
    const LinkAddress a = MustParse("udp://[::1]:5800");
    QCOMPARE(a.host, std::string("::1"));
    QCOMPARE(a.port, 5800);
    QCOMPARE(a.ToString(), std::string("udp://[::1]:5800"));
  }
  void udpBind() {
    const LinkAddress a = MustParse("udp://10.0.0.2:5800?bind=10.0.0.1:5801");
    QCOMPARE(a.bind_host, std::string("10.0.0.1"));
    QCOMPARE(a.bind_port, 5801);
    QCOMPARE(a.ToString(), std::string("udp://10.0.0.2:5800?bind=10.0.0.1:5801"));
    // Any local address, a fixed port; and a fixed address, an ephemeral port.
    const LinkAddress b = MustParse("udp://10.0.0.2:5800?bind=:5801");
    QVERIFY(b.bind_host.empty());
    QCOMPARE(b.bind_port, 5801);
    QCOMPARE(b.ToString(), std::string("udp://10.0.0.2:5800?bind=:5801"));
    const LinkAddress c = MustParse("udp://10.0.0.2:5800?bind=10.0.0.1:0");
    QCOMPARE(c.bind_port, 0);
    QCOMPARE(MustParse(c.ToString()).bind_host, std::string("10.0.0.1"));
  }
  void serialDefaultsTo921600() {
    const LinkAddress a = MustParse("serial:/dev/ttyUSB0");
    QCOMPARE(a.kind, LinkAddress::Kind::kSerial);
    QCOMPARE(a.device, std::string("/dev/ttyUSB0"));
    QCOMPARE(a.baud, 921600);
    QCOMPARE(a.ToString(), std::string("serial:/dev/ttyUSB0?baud=921600"));
  }
  void serialBaudAndPty() {
    const LinkAddress a = MustParse("serial:/dev/ttyACM1?baud=115200");
    QCOMPARE(a.baud, 115200);
    QCOMPARE(MustParse("serial:/dev/pts/7").device, std::string("/dev/pts/7"));
    for (int rate : {9600, 19200, 57600, 230400, 460800, 1000000, 4000000})
      QCOMPARE(MustParse("serial:/dev/ttyS0?baud=" + std::to_string(rate)).baud, rate);
  }
  void roundTrips() {
    for (const char* text :
         {"udp://192.168.1.20:5800", "udp://[fe80::1%eth0]:9?bind=[::]:0",
          "serial:/dev/serial/by-id/usb-FTDI_FT232R-if00-port0?baud=921600"}) {
      const LinkAddress a = MustParse(text);
      QCOMPARE(MustParse(a.ToString()).ToString(), a.ToString());
    }
  }

  void refusesEmptyAndUnknownKinds() {
    QVERIFY(Contains(Refusal(""), "no link given"));
    QVERIFY(Contains(Refusal("tcp://host:1"), "unknown kind of link"));
    QVERIFY(Contains(Refusal("/dev/ttyUSB0"), "unknown kind of link"));
    QVERIFY(Contains(Refusal("UDP://host:1"), "unknown kind of link"));
    QVERIFY(Contains(Refusal("udp://host:1 "), "no spaces"));
  }
  void refusesBadUdp() {
    const std::string port = Refusal("udp://host:99999");
    QVERIFY2(Contains(port, "udp://host:99999: ") && Contains(port, "port must be 1..65535"),
             port.c_str());
    QVERIFY(Contains(Refusal("udp://host:0"), "port must be 1..65535"));
    QVERIFY(Contains(Refusal("udp://host:-1"), "port must be 1..65535"));
    QVERIFY(Contains(Refusal("udp://host:12ab"), "not '12ab'"));
    QVERIFY(Contains(Refusal("udp://host"), "missing :PORT"));
    QVERIFY(Contains(Refusal("udp://host:"), "missing the port"));
    QVERIFY(Contains(Refusal("udp://:5800"), "missing the host"));
    QVERIFY(Contains(Refusal("udp://"), "missing HOST:PORT"));
    QVERIFY(Contains(Refusal("udp://::1:5800"), "in brackets"));
    QVERIFY(Contains(Refusal("udp://[::1:5800"), "closing ']'"));
    QVERIFY(Contains(Refusal("udp://[::1]5800"), "missing :PORT"));
    QVERIFY(Contains(Refusal("udp://[zz]:5800"), "not an IPv6 address"));
    QVERIFY(Contains(Refusal("udp://ho/st:5800"), "'ho/st' is not a host name"));
  }
  void refusesBadUdpOptions() {
    QVERIFY(Contains(Refusal("udp://h:1?baud=9600"), "unknown option 'baud'"));
    QVERIFY(Contains(Refusal("udp://h:1?bind"), "NAME=VALUE"));
    QVERIFY(Contains(Refusal("udp://h:1?bind=a:1&bind=b:2"), "bind given twice"));
    QVERIFY(Contains(Refusal("udp://h:1?bind=a:1&"), "trailing '&'"));
    QVERIFY(Contains(Refusal("udp://h:1?bind=a:70000"), "bind: port must be 0..65535"));
    QVERIFY(Contains(Refusal("udp://h:1?bind=a"), "bind: missing :PORT"));
  }
  void refusesBadSerial() {
    QVERIFY(Contains(Refusal("serial:"), "missing the device path"));
    QVERIFY(Contains(Refusal("serial:?baud=9600"), "missing the device path"));
    const std::string rate = Refusal("serial:/dev/ttyUSB0?baud=1234");
    QVERIFY2(Contains(rate, "serial:/dev/ttyUSB0?baud=1234: 1234 is not a standard baud rate (") &&
                 Contains(rate, "9600") && Contains(rate, "921600"),
             rate.c_str());
    QVERIFY(Contains(Refusal("serial:/dev/ttyUSB0?baud=fast"), "whole number, not 'fast'"));
    QVERIFY(Contains(Refusal("serial:/dev/ttyUSB0?baud="), "whole number, not ''"));
    QVERIFY(Contains(Refusal("serial:/dev/ttyUSB0?parity=even"), "unknown option 'parity'"));
    QVERIFY(Contains(Refusal("serial:/dev/ttyUSB0?baud=9600&baud=9600"), "baud given twice"));
  }
  void refusalLeavesNoAddress() {
    // The error pointer may be null: the caller only wants to know.
    QVERIFY(!ParseLinkAddress("udp://host:99999", nullptr));
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::LinkAddressTest)
#include "link_address_test.moc"
