// SPDX-License-Identifier: BSD-3-Clause
#include "Common/CheckedFileBuffer.h"

#include "Common/PrintableText.h"

#include <cerrno>
#include <string_view>

namespace mocap
{
namespace apps
{

CheckedFileBuffer::CheckedFileBuffer(std::FILE* file)
  : File(file)
  , Bytes(1 << 16)
{
  this->setp(this->Bytes.data(), this->Bytes.data() + this->Bytes.size());
}

bool CheckedFileBuffer::Drain()
{
  const std::size_t size = static_cast<std::size_t>(this->pptr() - this->pbase());
  this->setp(this->Bytes.data(), this->Bytes.data() + this->Bytes.size());
  const std::string_view bytes(this->Bytes.data(), size);
  const std::string escaped = this->Escaping && HasControls(bytes, this->KeptControls)
    ? EscapeControls(bytes, this->KeptControls)
    : std::string();
  const std::string_view written = escaped.empty() ? bytes : std::string_view(escaped);
  errno = 0;
  if (this->FirstError == 0 && !written.empty() &&
    std::fwrite(written.data(), 1, written.size(), this->File) != written.size())
  {
    this->FirstError = errno != 0 ? errno : EIO;
  }
  return this->FirstError == 0;
}

bool CheckedFileBuffer::Finish()
{
  errno = 0;
  if (this->Drain() && std::fflush(this->File) != 0)
  {
    this->FirstError = errno != 0 ? errno : EIO;
  }
  return this->FirstError == 0;
}

CheckedFileBuffer::int_type CheckedFileBuffer::overflow(int_type c)
{
  if (!this->Drain())
  {
    return traits_type::eof();
  }
  if (!traits_type::eq_int_type(c, traits_type::eof()))
  {
    *this->pptr() = traits_type::to_char_type(c);
    this->pbump(1);
  }
  return traits_type::not_eof(c);
}

int CheckedFileBuffer::sync()
{
  return this->Drain() ? 0 : -1;
}

} // namespace apps
} // namespace mocap
