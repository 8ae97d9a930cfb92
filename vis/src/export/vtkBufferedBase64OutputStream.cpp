// Buffered base64 encoding (RFC 4648 alphabet, '=' padding) for VTK's XML writers.
#include "export/vtkBufferedBase64OutputStream.h"

#include <vtkObjectFactory.h>

#include <algorithm>
#include <ostream>

vtkStandardNewMacro(vtkBufferedBase64OutputStream);
vtkStandardNewMacro(vtkStreamablePolyDataWriter);

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr std::size_t kTextCapacity = 1U << 16U; // characters per write to the ostream

inline void encodeTriplet(const unsigned char* in, char* out) {
    out[0] = kAlphabet[in[0] >> 2U];
    out[1] = kAlphabet[((in[0] & 0x03U) << 4U) | (in[1] >> 4U)];
    out[2] = kAlphabet[((in[1] & 0x0FU) << 2U) | (in[2] >> 6U)];
    out[3] = kAlphabet[in[2] & 0x3FU];
}

} // namespace

vtkBufferedBase64OutputStream::vtkBufferedBase64OutputStream() : m_text(kTextCapacity) {}

bool vtkBufferedBase64OutputStream::flush() {
    if (m_textSize > 0) {
        this->Stream->write(m_text.data(), static_cast<std::streamsize>(m_textSize));
        m_textSize = 0;
    }
    return !this->Stream->fail();
}

int vtkBufferedBase64OutputStream::StartWriting() {
    m_pendingCount = 0;
    m_textSize = 0;
    return 1;
}

int vtkBufferedBase64OutputStream::Write(void const* data, size_t length) {
    const auto* in = static_cast<const unsigned char*>(data);
    const unsigned char* end = in + length;
    // Complete a triplet begun by the previous call.
    while (m_pendingCount > 0 && in != end) {
        if (m_pendingCount < 2) {
            m_pending[m_pendingCount++] = *in++;
            continue;
        }
        const unsigned char triplet[3] = {m_pending[0], m_pending[1], *in++};
        if (m_textSize + 4 > m_text.size() && !flush()) {
            return 0;
        }
        encodeTriplet(triplet, m_text.data() + m_textSize);
        m_textSize += 4;
        m_pendingCount = 0;
    }
    while (end - in >= 3) {
        if (m_textSize + 4 > m_text.size() && !flush()) {
            return 0;
        }
        // Encode as many whole triplets as fit in the buffer in one tight loop.
        const std::size_t room = (m_text.size() - m_textSize) / 4;
        const std::size_t triplets = std::min(room, static_cast<std::size_t>(end - in) / 3);
        char* out = m_text.data() + m_textSize;
        for (std::size_t i = 0; i < triplets; ++i) {
            encodeTriplet(in, out);
            in += 3;
            out += 4;
        }
        m_textSize += 4 * triplets;
    }
    while (in != end) {
        m_pending[m_pendingCount++] = *in++;
    }
    return 1;
}

int vtkBufferedBase64OutputStream::EndWriting() {
    if (m_pendingCount > 0) {
        if (m_textSize + 4 > m_text.size() && !flush()) {
            return 0;
        }
        char* out = m_text.data() + m_textSize;
        const unsigned char a = m_pending[0];
        const unsigned char b = m_pendingCount == 2 ? m_pending[1] : 0;
        out[0] = kAlphabet[a >> 2U];
        out[1] = kAlphabet[((a & 0x03U) << 4U) | (b >> 4U)];
        out[2] = m_pendingCount == 2 ? kAlphabet[(b & 0x0FU) << 2U] : '=';
        out[3] = '=';
        m_textSize += 4;
        m_pendingCount = 0;
    }
    return flush() ? 1 : 0;
}
