groove_add_executable(groove-exchange SOURCES main.cpp exchange_messages.cpp DEPS groove::runtime)
